//! A pattern whose panels carry their class slot, and the part of it an instruction shows:
//! panels whose slot is switched off are hidden, and so are the stitches left dangling.

use pattern::Pattern;
use pattern::classes::CLASS_SLOTS;
use pattern::export::layout::is_drawable;

/// The class slot of each panel of `pattern` named by its slot's key (as the network names them,
/// and so a shared design).
pub fn slots_by_panel_name(pattern: &Pattern) -> Vec<(String, usize)> {
    pattern
        .panels
        .keys()
        .filter_map(|name| {
            CLASS_SLOTS
                .iter()
                .position(|(key, _)| key == name)
                .map(|slot| (name.clone(), slot))
        })
        .collect()
}

/// A sewing pattern with the class slot of each panel, as predicted or as restored from a link.
#[derive(Clone, Debug, PartialEq)]
pub struct SlottedPattern {
    /// The sewing pattern (cm).
    pub pattern: Pattern,
    /// Each panel's name and class slot.
    pub panel_slots: Vec<(String, usize)>,
}

impl SlottedPattern {
    /// The slot of panel `name`, if it has one.
    pub fn slot_of(&self, name: &str) -> Option<usize> {
        self.panel_slots
            .iter()
            .find(|(n, _)| n == name)
            .map(|&(_, slot)| slot)
    }

    /// The pattern as shown: only panels whose slot `is_on` (and panels without a slot), only
    /// panels that can be drawn, and only the stitches between the panels kept.
    pub fn shown(&self, is_on: impl Fn(usize) -> bool) -> SlottedPattern {
        let mut pattern = self.pattern.clone();
        pattern
            .panels
            .retain(|name, panel| is_drawable(panel) && self.slot_of(name).is_none_or(&is_on));
        let kept = pattern.panels.clone();
        pattern.stitches.retain(|s| {
            s.sides.iter().all(|side| {
                kept.get(&side.panel)
                    .is_some_and(|p| side.edge < p.edges.len())
            })
        });
        let panel_slots = self
            .panel_slots
            .iter()
            .filter(|(n, _)| kept.contains_key(n))
            .cloned()
            .collect();
        SlottedPattern {
            pattern,
            panel_slots,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::classes::class_slot;
    use pattern::templates::template;

    fn with_template_slots(pattern: Pattern, garment: &str) -> SlottedPattern {
        let panel_slots = pattern
            .panels
            .keys()
            .filter_map(|name| class_slot(garment, name).map(|slot| (name.clone(), slot)))
            .collect();
        SlottedPattern {
            pattern,
            panel_slots,
        }
    }

    #[test]
    fn switching_the_sleeve_slots_off_hides_the_sleeves_and_their_stitches() {
        let tee = with_template_slots(template("tee").unwrap(), "tee");
        assert_eq!(tee.panel_slots.len(), tee.pattern.panels.len());
        let sleeves: Vec<usize> = (3..=6).collect();
        let shown = tee.shown(|slot| !sleeves.contains(&slot));
        let mut names: Vec<&String> = shown.pattern.panels.keys().collect();
        names.sort();
        assert_eq!(names, ["back", "front"]);
        assert!(shown.pattern.stitches.len() < tee.pattern.stitches.len());
        assert!(
            shown
                .pattern
                .stitches
                .iter()
                .all(|s| s.sides.iter().all(|side| names.contains(&&side.panel)))
        );
        assert_eq!(tee.shown(|_| true), tee);
    }

    #[test]
    fn a_panel_naming_a_missing_vertex_is_not_shown() {
        let mut tee = with_template_slots(template("tee").unwrap(), "tee");
        tee.pattern.panels.get_mut("front").unwrap().edges[0].endpoints = [0, 99];
        let shown = tee.shown(|_| true);
        assert!(!shown.pattern.panels.contains_key("front"));
        assert_eq!(shown.pattern.panels.len(), tee.pattern.panels.len() - 1);
    }
}
