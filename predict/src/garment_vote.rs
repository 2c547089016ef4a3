//! The network's vote on which panels a scan has, kept to the sets real garments have: of every
//! garment's slot set ([`pattern::garment_sets`]), the one most likely under the views' presence
//! confidences taken as independent probabilities, so that one wavering slot cannot leave three
//! sleeves or half a hood. Where the plain vote (each slot above the decision threshold) is
//! already a garment's set, it is the one chosen.

use model::SLOT_COUNT;
use model::inference::DECISION_THRESHOLD;
use pattern::garment_sets::{SlotSet, garment_slot_sets};

/// Confidences are clamped this far from 0 and 1 before their logarithms are taken.
const CONFIDENCE_FLOOR: f32 = 1e-4;

/// The garment slot set most likely under `confidences` (one per slot), or `None` when no slot
/// is more likely present than not: the network sees no garment panel at all.
pub fn garment_vote(confidences: &[f32]) -> Option<SlotSet> {
    if !confidences.iter().any(|&c| c > DECISION_THRESHOLD) {
        return None;
    }
    let log_likelihood = |set: &SlotSet| -> f32 {
        (0..SLOT_COUNT)
            .map(|slot| {
                let c = confidences[slot].clamp(CONFIDENCE_FLOOR, 1.0 - CONFIDENCE_FLOOR);
                if set[slot] { c.ln() } else { (1.0 - c).ln() }
            })
            .sum()
    };
    garment_slot_sets()
        .iter()
        .max_by(|a, b| log_likelihood(a).total_cmp(&log_likelihood(b)))
        .copied()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::classes::CLASS_SLOTS;
    use pattern::garment_sets::{is_garment_slot_set, template_slot_set};

    fn confidences(present: &[(&str, f32)]) -> Vec<f32> {
        CLASS_SLOTS
            .iter()
            .map(|(key, _)| present.iter().find(|(k, _)| k == key).map_or(0.02, |p| p.1))
            .collect()
    }

    #[test]
    fn a_clear_tee_vote_is_kept_as_it_is() {
        let vote = garment_vote(&confidences(&[
            ("top_front", 0.97),
            ("top_back", 0.96),
            ("sleeve_lf", 0.9),
            ("sleeve_lb", 0.92),
            ("sleeve_rf", 0.88),
            ("sleeve_rb", 0.91),
        ]));
        assert_eq!(vote, template_slot_set("tee"));
    }

    #[test]
    fn a_wavering_fourth_sleeve_joins_the_other_three() {
        // Three sleeve panels clearly present and the fourth at 40%: four sleeves (log
        // likelihood ln 0.4) beat a sleeveless top (3 ln 0.1 for the three dropped).
        let vote = garment_vote(&confidences(&[
            ("top_front", 0.97),
            ("top_back", 0.96),
            ("sleeve_lf", 0.9),
            ("sleeve_lb", 0.9),
            ("sleeve_rf", 0.9),
            ("sleeve_rb", 0.4),
        ]))
        .unwrap();
        assert_eq!(Some(vote), template_slot_set("tee"));
    }

    #[test]
    fn half_a_hood_is_dropped_when_it_is_the_less_likely_half() {
        let vote = garment_vote(&confidences(&[
            ("top_front", 0.97),
            ("top_back", 0.96),
            ("sleeve_lf", 0.9),
            ("sleeve_lb", 0.9),
            ("sleeve_rf", 0.9),
            ("sleeve_rb", 0.9),
            ("hood_left", 0.55),
            ("hood_right", 0.1),
        ]))
        .unwrap();
        assert!(is_garment_slot_set(&vote));
        assert_eq!(Some(vote), template_slot_set("tee"));
    }

    #[test]
    fn no_confident_slot_is_no_garment() {
        assert_eq!(garment_vote(&confidences(&[("top_front", 0.3)])), None);
    }
}
