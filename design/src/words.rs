//! Splitting a prompt into lowercase words that remember where they stand in the text.

use std::ops::Range;

/// One word of a prompt.
#[derive(Clone, Debug, PartialEq)]
pub struct Word {
    /// The word in lowercase, apostrophes dropped.
    pub text: String,
    /// Its byte range in the prompt.
    pub span: Range<usize>,
}

/// The words of `text`: runs of letters, digits and apostrophes; everything else separates.
pub fn words(text: &str) -> Vec<Word> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, c) in text.char_indices().chain([(text.len(), ' ')]) {
        let inside = c.is_alphanumeric() || c == '\'';
        match (start, inside) {
            (None, true) => start = Some(i),
            (Some(s), false) => {
                let lower: String = text[s..i]
                    .chars()
                    .filter(|&c| c != '\'')
                    .flat_map(char::to_lowercase)
                    .collect();
                if !lower.is_empty() {
                    out.push(Word {
                        text: lower,
                        span: s..i,
                    });
                }
                start = None;
            }
            _ => {}
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_are_lowercase_and_keep_their_spans() {
        let text = "Make it a T-Shirt, please!";
        let found = words(text);
        let texts: Vec<&str> = found.iter().map(|w| w.text.as_str()).collect();
        assert_eq!(texts, ["make", "it", "a", "t", "shirt", "please"]);
        assert_eq!(&text[found[4].span.clone()], "Shirt");
    }

    #[test]
    fn apostrophes_join_and_lone_ones_vanish() {
        let texts: Vec<String> = words("don't ' ÉCHARPE")
            .into_iter()
            .map(|w| w.text)
            .collect();
        assert_eq!(texts, ["dont", "écharpe"]);
        assert!(words("  ,;!  ").is_empty());
    }
}
