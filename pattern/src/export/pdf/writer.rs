//! A minimal PDF 1.4 file writer: numbered objects, deflated streams, and an exact xref table.

use std::fmt::Write;

use miniz_oxide::deflate::compress_to_vec_zlib;

/// Deflate level of content streams.
const DEFLATE_LEVEL: u8 = 6;

/// A PDF object number.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ObjectId(pub usize);

impl ObjectId {
    /// The reference to the object, as in `3 0 R`.
    pub fn r(self) -> String {
        format!("{} 0 R", self.0)
    }
}

/// Writes objects in any order and ends the file with the xref table and trailer.
#[derive(Debug)]
pub struct PdfWriter {
    out: Vec<u8>,
    /// The byte offset of each object by number minus one; `None` until it is written.
    offsets: Vec<Option<usize>>,
}

impl PdfWriter {
    /// A file with the PDF 1.4 header (and the binary comment that marks it as binary).
    pub fn new() -> PdfWriter {
        let mut out = b"%PDF-1.4\n%".to_vec();
        out.extend_from_slice(&[0xe2, 0xe3, 0xcf, 0xd3, b'\n']);
        PdfWriter {
            out,
            offsets: Vec::new(),
        }
    }

    /// A new object number, to refer to before the object is written.
    pub fn reserve(&mut self) -> ObjectId {
        self.offsets.push(None);
        ObjectId(self.offsets.len())
    }

    /// Writes object `id` with the dictionary or value `body`.
    pub fn object(&mut self, id: ObjectId, body: &str) {
        self.begin(id);
        self.out.extend_from_slice(body.as_bytes());
        self.out.extend_from_slice(b"\nendobj\n");
    }

    /// Writes object `id` as a deflated stream of `data`.
    pub fn stream(&mut self, id: ObjectId, data: &[u8]) {
        let packed = compress_to_vec_zlib(data, DEFLATE_LEVEL);
        self.begin(id);
        let dict = format!(
            "<< /Length {} /Filter /FlateDecode >>\nstream\n",
            packed.len()
        );
        self.out.extend_from_slice(dict.as_bytes());
        self.out.extend_from_slice(&packed);
        self.out.extend_from_slice(b"\nendstream\nendobj\n");
    }

    /// The finished file with catalog `root` and document information `info`; objects
    /// reserved but never written become `null`.
    pub fn finish(mut self, root: ObjectId, info: ObjectId) -> Vec<u8> {
        for i in 0..self.offsets.len() {
            if self.offsets[i].is_none() {
                self.object(ObjectId(i + 1), "null");
            }
        }
        let xref_at = self.out.len();
        let mut tail = String::new();
        let _ = write!(
            tail,
            "xref\n0 {}\n0000000000 65535 f \n",
            self.offsets.len() + 1
        );
        for offset in &self.offsets {
            let _ = writeln!(tail, "{:010} 00000 n ", offset.unwrap_or(0));
        }
        let _ = write!(
            tail,
            "trailer\n<< /Size {} /Root {} /Info {} >>\nstartxref\n{xref_at}\n%%EOF\n",
            self.offsets.len() + 1,
            root.r(),
            info.r()
        );
        self.out.extend_from_slice(tail.as_bytes());
        self.out
    }

    fn begin(&mut self, id: ObjectId) {
        if let Some(slot) = self.offsets.get_mut(id.0.wrapping_sub(1)) {
            *slot = Some(self.out.len());
        }
        self.out
            .extend_from_slice(format!("{} 0 obj\n", id.0).as_bytes());
    }
}

/// A PDF literal string `(...)` holding `text` in WinAnsiEncoding; characters it cannot hold
/// become `?`.
pub fn pdf_string(text: &str) -> String {
    let mut out = String::from("(");
    for c in text.chars() {
        match c {
            '(' | ')' | '\\' => {
                out.push('\\');
                out.push(c);
            }
            ' '..='~' => out.push(c),
            _ => match win_ansi(c) {
                Some(byte) => {
                    let _ = write!(out, "\\{byte:03o}");
                }
                None => out.push('?'),
            },
        }
    }
    out.push(')');
    out
}

/// The WinAnsiEncoding byte of a character beyond ASCII, if it has one.
fn win_ansi(c: char) -> Option<u8> {
    let byte = match c {
        '\u{a0}'..='\u{ff}' => c as u32 as u8,
        '€' => 0x80,
        '…' => 0x85,
        '‘' => 0x91,
        '’' => 0x92,
        '“' => 0x93,
        '”' => 0x94,
        '•' => 0x95,
        '–' => 0x96,
        '—' => 0x97,
        _ => return None,
    };
    Some(byte)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn xref_offsets_point_at_their_objects() {
        let mut w = PdfWriter::new();
        let (a, b, c) = (w.reserve(), w.reserve(), w.reserve());
        w.object(b, "<< /Type /Pages /Kids [] /Count 0 >>");
        w.object(a, &format!("<< /Type /Catalog /Pages {} >>", b.r()));
        let bytes = w.finish(a, c);
        let text = String::from_utf8_lossy(&bytes);
        let start: usize = text
            .rsplit("startxref\n")
            .next()
            .and_then(|t| t.lines().next())
            .unwrap()
            .parse()
            .unwrap();
        assert!(bytes[start..].starts_with(b"xref\n0 4\n"));
        let table = String::from_utf8_lossy(&bytes[start..]);
        let entries: Vec<&str> = table.lines().skip(3).take(3).collect();
        for (i, entry) in entries.iter().enumerate() {
            assert_eq!(entry.len(), 19, "{entry:?} plus its newline is 20 bytes");
            let offset: usize = entry[..10].parse().unwrap();
            assert!(bytes[offset..].starts_with(format!("{} 0 obj\n", i + 1).as_bytes()));
        }
    }

    #[test]
    fn strings_escape_delimiters_and_encode_latin_text() {
        assert_eq!(pdf_string(r"a(b)\c"), r"(a\(b\)\\c)");
        assert_eq!(pdf_string("café–Ω"), r"(caf\351\226?)");
    }
}
