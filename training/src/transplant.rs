//! Part transplants: a training garment with one of its part groups (the sleeves, the
//! waistband, the whole top) taken off, or with another garment's put on. The seen garment types
//! never pair some groups (sleeves with a skirt, a fitted waistband dress top with trousers), and
//! a network that never met those combinations predicts the panels of the seen type they most
//! resemble (a dress with sleeves came out with a flared tee front); transplants show it the
//! combinations, built from the seen garments' own panels, points and targets.
//!
//! A group moves only with the panels whose cut depends on it. The hood does not move alone: a
//! hooded back has a neckline of 9 edges where a plain back has 8, so a hood taken off or put on
//! by itself taught the network backs that contradict every real garment; it moves with its
//! whole top.
//!
//! Every training garment is draped on the same body in the same pose, so parts of two garments
//! put together in scan coordinates sit where they would be worn.

use crate::batch::{ExampleOutline, TrainingExample};
use model::SLOT_COUNT;
use model::unit_frame::FRAME_SCALE_CM;
use pattern::garment_sets::{SlotSet, template_slot_set};
use pattern::templates::SEEN_TYPES;

/// Where an example's cloud sits in scan coordinates and which slot each point belongs to.
#[derive(Clone, Debug, PartialEq)]
pub struct PointOrigins {
    /// The unit frame's centre in scan coordinates (cm).
    pub centre: [f32; 3],
    /// Each point's class slot (`drape::points_file::NO_SLOT` for none).
    pub slots: Vec<u8>,
}

/// Slots worn or taken off together, and the slots one of which a garment needs to wear them.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PartGroup {
    /// What the group is, for messages.
    pub name: &'static str,
    /// Its slots.
    pub slots: &'static [usize],
    /// A garment with any of these slots can wear the group.
    pub hosts: &'static [usize],
}

/// The bodice slots: top_front, top_front_left, top_back.
const BODICES: &[usize] = &[0, 1, 2];

/// The lower-body slots: the skirts' and the trousers' panels, not the waistband.
const LOWER_BODY: &[usize] = &[9, 10, 11, 12, 13, 14, 15, 16, 19, 20, 21, 22];

/// The part groups transplanted.
pub const PART_GROUPS: [PartGroup; 3] = [
    PartGroup {
        name: "sleeves",
        slots: &[3, 4, 5, 6],
        hosts: BODICES,
    },
    PartGroup {
        name: "waistband",
        slots: &[17, 18],
        hosts: LOWER_BODY,
    },
    PartGroup {
        name: "top",
        slots: &[0, 1, 2, 3, 4, 5, 6, 7, 8],
        hosts: LOWER_BODY,
    },
];

impl PartGroup {
    /// Whether `example` has any of the group's panels.
    pub fn worn_by(&self, example: &TrainingExample) -> bool {
        self.worn_in(&example.presence)
    }

    /// Whether `example` lacks the group and has a slot that can wear it.
    pub fn fits(&self, example: &TrainingExample) -> bool {
        self.fits_in(&example.presence)
    }

    /// Whether `example` wears the group and keeps a slot that wore it once it is taken off
    /// (a tee can lose its sleeves, but not its whole top).
    pub fn removable_from(&self, example: &TrainingExample) -> bool {
        self.removable_in(&example.presence)
    }

    fn worn_in(&self, presence: &[bool]) -> bool {
        self.slots.iter().any(|&s| presence[s])
    }

    fn fits_in(&self, presence: &[bool]) -> bool {
        !self.worn_in(presence) && self.hosted_in(presence)
    }

    fn removable_in(&self, presence: &[bool]) -> bool {
        self.worn_in(presence) && self.hosted_in(presence)
    }

    fn hosted_in(&self, presence: &[bool]) -> bool {
        self.hosts.iter().any(|&s| presence[s])
    }

    fn holds(&self, slot: usize) -> bool {
        self.slots.contains(&slot)
    }
}

/// Every slot set one transplant makes from garments whose slot sets are `sets` (the training
/// types'): each with a part group taken off, or with another's put on, as
/// [`crate::training_set::TrainingSet`] draws them. A slot set neither in `sets` nor here is one
/// that training never shows the network.
pub fn transplanted_slot_sets(sets: &[SlotSet]) -> Vec<SlotSet> {
    let mut made = Vec::new();
    for group in &PART_GROUPS {
        for set in sets {
            if group.removable_in(set) {
                made.push(std::array::from_fn(|s| set[s] && !group.holds(s)));
            }
            if !group.fits_in(set) {
                continue;
            }
            for donor in sets.iter().filter(|d| group.worn_in(&d[..])) {
                made.push(std::array::from_fn(|s| {
                    if group.holds(s) { donor[s] } else { set[s] }
                }));
            }
        }
    }
    made.sort();
    made.dedup();
    made
}

/// Whether training shows the network garment type `name`'s slot set: a seen type has it, or
/// one transplant of the seen types' garments builds it; `None` for an unknown type.
pub fn built_by_training(name: &str) -> Option<bool> {
    let set = template_slot_set(name)?;
    let seen: Vec<SlotSet> = SEEN_TYPES
        .iter()
        .filter_map(|t| template_slot_set(t))
        .collect();
    Some(seen.contains(&set) || transplanted_slot_sets(&seen).contains(&set))
}

/// One garment's share of a transplant: the slots taken from it.
struct Part<'a> {
    example: &'a TrainingExample,
    origins: &'a PointOrigins,
    takes: Vec<bool>,
}

/// `example` without `group`'s points and panels, recentred.
pub fn take_off(
    example: &TrainingExample,
    origins: &PointOrigins,
    group: &PartGroup,
) -> (TrainingExample, PointOrigins) {
    let takes = (0..SLOT_COUNT).map(|s| !group.holds(s)).collect();
    combine(&[Part {
        example,
        origins,
        takes,
    }])
}

/// `receiver` wearing `donor`'s `group` (points and panels), recentred. Stitches between the
/// group and the receiver's panels are the donor's, kept where the receiver's panel at the other
/// end has as many edges as the donor's.
pub fn put_on(
    receiver: (&TrainingExample, &PointOrigins),
    donor: (&TrainingExample, &PointOrigins),
    group: &PartGroup,
) -> (TrainingExample, PointOrigins) {
    combine(&[
        Part {
            example: receiver.0,
            origins: receiver.1,
            takes: (0..SLOT_COUNT).map(|s| !group.holds(s)).collect(),
        },
        Part {
            example: donor.0,
            origins: donor.1,
            takes: (0..SLOT_COUNT).map(|s| group.holds(s)).collect(),
        },
    ])
}

/// The garment made of `parts`: each part's points and targets of the slots it gives.
fn combine(parts: &[Part]) -> (TrainingExample, PointOrigins) {
    let owner: Vec<Option<usize>> = (0..SLOT_COUNT)
        .map(|s| (0..parts.len()).find(|&p| parts[p].takes[s] && parts[p].example.presence[s]))
        .collect();
    let mut scan_points = Vec::new();
    let mut slots = Vec::new();
    for part in parts {
        for (point, &slot) in part.example.points.chunks_exact(3).zip(&part.origins.slots) {
            let from_part = part.takes.get(slot as usize).copied().unwrap_or(true);
            if from_part {
                scan_points
                    .push([0, 1, 2].map(|a| point[a] * FRAME_SCALE_CM + part.origins.centre[a]));
                slots.push(slot);
            }
        }
    }
    let count = scan_points.len().max(1) as f32;
    let centre = [0, 1, 2].map(|a| scan_points.iter().map(|p| p[a]).sum::<f32>() / count);
    let points = scan_points
        .iter()
        .flat_map(|p| [0, 1, 2].map(|a| (p[a] - centre[a]) / FRAME_SCALE_CM))
        .collect();

    let presence: Vec<bool> = owner.iter().map(Option::is_some).collect();
    let mut masks = Vec::new();
    let mut rotations = vec![0.0; SLOT_COUNT * 4];
    let mut translations = vec![0.0; SLOT_COUNT * 3];
    for slot in 0..SLOT_COUNT {
        rotations[slot * 4 + 3] = 1.0;
        let Some(p) = owner[slot] else { continue };
        let (example, from) = (parts[p].example, parts[p].origins.centre);
        masks.extend_from_slice(example.slot_mask(slot).unwrap_or_default());
        rotations[slot * 4..slot * 4 + 4]
            .copy_from_slice(&example.rotations[slot * 4..slot * 4 + 4]);
        for a in 0..3 {
            let unit = example.translations[slot * 3 + a];
            translations[slot * 3 + a] = unit + (from[a] - centre[a]) / FRAME_SCALE_CM;
        }
    }
    let example = TrainingExample {
        points,
        presence: presence.clone(),
        active: presence,
        use_sketch: vec![false; SLOT_COUNT],
        sketches: None,
        masks,
        rotations,
        translations,
        outline: combined_outline(parts, &owner),
    };
    (example, PointOrigins { centre, slots })
}

/// The outlines of the slots each part gives and the stitches between them; `None` unless
/// every part has outlines.
fn combined_outline(parts: &[Part], owner: &[Option<usize>]) -> Option<ExampleOutline> {
    let outlines: Vec<&ExampleOutline> = parts
        .iter()
        .map(|p| p.example.outline.as_ref())
        .collect::<Option<_>>()?;
    let edges_per_slot = outlines[0].edge_mask.len() / SLOT_COUNT;
    let edge_count = |outline: &ExampleOutline, slot: usize| {
        outline.edge_mask[slot * edges_per_slot..(slot + 1) * edges_per_slot]
            .iter()
            .filter(|&&e| e)
            .count()
    };
    let mut edges = vec![0.0; SLOT_COUNT * edges_per_slot * 4];
    let mut edge_mask = vec![false; SLOT_COUNT * edges_per_slot];
    for (slot, owner) in owner.iter().enumerate() {
        let Some(p) = *owner else { continue };
        let (from, to) = (slot * edges_per_slot, (slot + 1) * edges_per_slot);
        edges[from * 4..to * 4].copy_from_slice(&outlines[p].edges[from * 4..to * 4]);
        edge_mask[from..to].copy_from_slice(&outlines[p].edge_mask[from..to]);
    }
    let mut stitches = Vec::new();
    for (p, outline) in outlines.iter().enumerate() {
        for &(a, b) in &outline.stitches {
            let (slot_a, slot_b) = (a / edges_per_slot, b / edges_per_slot);
            let matches = |slot: usize| match owner[slot] {
                Some(q) if q == p => true,
                Some(q) => edge_count(outlines[q], slot) == edge_count(outline, slot),
                None => false,
            };
            let gives = |slot: usize| owner[slot] == Some(p);
            if (gives(slot_a) || gives(slot_b)) && matches(slot_a) && matches(slot_b) {
                stitches.push((a, b));
            }
        }
    }
    stitches.sort_unstable();
    stitches.dedup();
    Some(ExampleOutline {
        edges,
        edge_mask,
        stitches,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthetic::synthetic_examples;
    use model::network::PersonalTailorConfig;

    const SLEEVES: PartGroup = PART_GROUPS[0];
    const TOP: PartGroup = PART_GROUPS[2];

    /// A tee-like example (bodices and sleeves) and a dress-like one (bodices and a skirt), their
    /// points labelled by slot in turn and set apart so that parts can be told by position.
    fn tee_and_dress() -> [(TrainingExample, PointOrigins); 2] {
        let config = PersonalTailorConfig::tiny();
        let base = synthetic_examples(&config, 1, 5).remove(0);
        let make = |slots: &[usize], centre: [f32; 3]| {
            let mut example = base.clone();
            let per_mask = example.masks.len() / example.presence.iter().filter(|&&p| p).count();
            example.presence = (0..SLOT_COUNT).map(|s| slots.contains(&s)).collect();
            example.active = example.presence.clone();
            example.masks = slots
                .iter()
                .flat_map(|&s| vec![s as f32; per_mask])
                .collect();
            for (slot, t) in example.translations.chunks_exact_mut(3).enumerate() {
                t.fill(slot as f32 * 0.01);
            }
            let outline = example.outline.as_mut().unwrap();
            let per_slot = outline.edge_mask.len() / SLOT_COUNT;
            outline.edge_mask = (0..SLOT_COUNT * per_slot)
                .map(|flat| slots.contains(&(flat / per_slot)) && flat % per_slot < 3)
                .collect();
            outline.stitches = vec![(3 * per_slot, 0), (per_slot * 9 + 1, 1)];
            let n = example.points.len() / 3;
            let labels = (0..n).map(|i| slots[i % slots.len()] as u8).collect();
            (
                example,
                PointOrigins {
                    centre,
                    slots: labels,
                },
            )
        };
        [
            make(&[0, 2, 3, 4, 5, 6], [0.0, 10.0, 0.0]),
            make(&[0, 2, 9, 10], [0.0, -20.0, 0.0]),
        ]
    }

    fn scan_points(example: &TrainingExample, origins: &PointOrigins) -> Vec<[f32; 3]> {
        example
            .points
            .chunks_exact(3)
            .map(|p| [0, 1, 2].map(|a| p[a] * FRAME_SCALE_CM + origins.centre[a]))
            .collect()
    }

    #[test]
    fn taking_the_sleeves_off_removes_their_points_and_targets_and_recentres() {
        let [(tee, tee_origins), _] = tee_and_dress();
        assert!(SLEEVES.worn_by(&tee) && !SLEEVES.fits(&tee));
        let (bare, origins) = take_off(&tee, &tee_origins, &SLEEVES);
        assert!(!SLEEVES.worn_by(&bare));
        assert!(origins.slots.iter().all(|&s| !SLEEVES.holds(s as usize)));
        assert_eq!(origins.slots.len() * 3, bare.points.len());
        let mean = |axis: usize| bare.points.iter().skip(axis).step_by(3).sum::<f32>();
        assert!((0..3).all(|a| mean(a).abs() < 1e-3));
        assert_eq!(
            bare.masks,
            [
                vec![0.0; bare.masks.len() / 2],
                vec![2.0; bare.masks.len() / 2]
            ]
            .concat()
        );
        let kept: Vec<[f32; 3]> = scan_points(&tee, &tee_origins)
            .into_iter()
            .zip(&tee_origins.slots)
            .filter(|(_, s)| !SLEEVES.holds(**s as usize))
            .map(|(p, _)| p)
            .collect();
        for (a, b) in kept.iter().zip(scan_points(&bare, &origins)) {
            assert!((0..3).all(|i| (a[i] - b[i]).abs() < 1e-3));
        }
        let outline = bare.outline.unwrap();
        assert!(outline.stitches.is_empty(), "{:?}", outline.stitches);
    }

    #[test]
    fn putting_sleeves_on_keeps_each_panel_where_it_was_worn() {
        let [(tee, tee_origins), (dress, dress_origins)] = tee_and_dress();
        assert!(SLEEVES.fits(&dress));
        let (sleeved, origins) = put_on((&dress, &dress_origins), (&tee, &tee_origins), &SLEEVES);
        let expected: Vec<bool> = (0..SLOT_COUNT)
            .map(|s| [0, 2, 3, 4, 5, 6, 9, 10].contains(&s))
            .collect();
        assert_eq!(sleeved.presence, expected);
        assert_eq!(origins.slots.len() * 3, sleeved.points.len());
        for (slot, from) in [(0, &dress_origins), (3, &tee_origins), (9, &dress_origins)] {
            let before = slot as f32 * 0.01 * FRAME_SCALE_CM + from.centre[1];
            let after = sleeved.translations[slot * 3 + 1] * FRAME_SCALE_CM + origins.centre[1];
            assert!(
                (before - after).abs() < 1e-3,
                "slot {slot}: {before} vs {after}"
            );
        }
        let per_mask = sleeved.masks.len() / 8;
        let mask_values: Vec<f32> = sleeved.masks.chunks_exact(per_mask).map(|m| m[0]).collect();
        assert_eq!(mask_values, [0.0, 2.0, 3.0, 4.0, 5.0, 6.0, 9.0, 10.0]);
        let per_slot = sleeved.outline.as_ref().unwrap().edge_mask.len() / SLOT_COUNT;
        let stitches = &sleeved.outline.as_ref().unwrap().stitches;
        assert!(
            stitches.contains(&(3 * per_slot, 0)),
            "the sleeve keeps its bodice seam"
        );
        assert!(
            stitches.contains(&(per_slot * 9 + 1, 1)),
            "the skirt keeps its seam"
        );
    }

    #[test]
    fn a_top_moves_whole_from_a_garment_with_a_lower_body_to_one_without() {
        let [(tee, tee_origins), (dress, dress_origins)] = tee_and_dress();
        assert!(TOP.worn_by(&tee) && !TOP.removable_from(&tee) && !TOP.fits(&tee));
        assert!(TOP.removable_from(&dress));
        let (skirt, skirt_origins) = take_off(&dress, &dress_origins, &TOP);
        let slots_of = |e: &TrainingExample| -> Vec<usize> {
            (0..SLOT_COUNT).filter(|&s| e.presence[s]).collect()
        };
        assert_eq!(slots_of(&skirt), [9, 10]);
        assert!(TOP.fits(&skirt) && !TOP.removable_from(&skirt));
        let (outfit, origins) = put_on((&skirt, &skirt_origins), (&tee, &tee_origins), &TOP);
        assert_eq!(slots_of(&outfit), [0, 2, 3, 4, 5, 6, 9, 10]);
        assert_eq!(origins.slots.len() * 3, outfit.points.len());
        let stitches = &outfit.outline.as_ref().unwrap().stitches;
        let per_slot = outfit.outline.as_ref().unwrap().edge_mask.len() / SLOT_COUNT;
        assert!(
            stitches.contains(&(3 * per_slot, 0)),
            "the tee's sleeve seam comes along"
        );
    }

    fn slot_set(slots: &[usize]) -> SlotSet {
        std::array::from_fn(|s| slots.contains(&s))
    }

    #[test]
    fn one_transplant_of_a_tee_and_a_dress_makes_three_new_slot_sets() {
        let tee = slot_set(&[0, 2, 3, 4, 5, 6]);
        let dress = slot_set(&[0, 2, 9, 10]);
        let made = transplanted_slot_sets(&[tee, dress]);
        // The tee without its sleeves; the dress with the tee's sleeves; the dress's skirt
        // without its top. No waistband is worn, and the tee has nothing to keep without its top.
        let mut expected = vec![
            slot_set(&[0, 2]),
            slot_set(&[0, 2, 3, 4, 5, 6, 9, 10]),
            slot_set(&[9, 10]),
        ];
        expected.sort();
        assert_eq!(made, expected);
    }

    #[test]
    fn training_builds_every_unseen_type_but_the_hooded_tee() {
        let built: Vec<&str> = pattern::templates::UNSEEN_TYPES
            .iter()
            .copied()
            .filter(|t| built_by_training(t) == Some(true))
            .collect();
        // The hood moves only with a whole top, which only a lower body can wear, so a tee's
        // bodice and sleeves never meet a hood.
        assert_eq!(built.len(), 6, "{built:?}");
        assert_eq!(built_by_training("tee_hood"), Some(false));
        assert_eq!(built_by_training("tee"), Some(true));
        assert_eq!(built_by_training("no_such_type"), None);
    }
}
