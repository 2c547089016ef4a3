//! Design variants for the sketch transfers: a dataset garment's pattern remade from its
//! template with the values of the parameters that act on one panel drawn again (the rest as
//! the garment has them), the pattern a user sketching that panel differently wants. Only
//! parameters that act on nothing but the panel and the panels allowed to follow it (its
//! counterpart on the other side, the panels sewn to either) are drawn: a variant differs in the
//! sketched panel and its seams, as a sketch can say.

use std::collections::BTreeMap;

use pattern::Pattern;
use pattern::normalize::normalize_edge_loops;
use pattern::parameters::ParameterValue;
use pattern::sampling::{apply_parameters, draw_values};
use pattern::templates::template;
use rand_chacha::rand_core::RngCore;

/// The farthest (cm) any vertex of a panel may lie from the garment's own when the template is
/// remade with the garment's values: further, and the garment was made some other way (graded to
/// another body), so no variant is drawn.
const REMADE_WITHIN_CM: f64 = 0.01;

/// A vertex moved by more than this (cm) changes its panel.
const CHANGED_CM: f64 = 0.1;

/// How far (cm) the sketched panel's farthest vertex must move for a draw to count as a
/// different design of it.
const LEAST_CHANGE_CM: f64 = 2.0;

/// Draws before giving up on a variant.
const DRAWS: usize = 20;

/// A variant of a garment's design.
#[derive(Clone, Debug)]
pub struct Variant {
    /// The variant's pattern (its panels named as the garment's).
    pub pattern: Pattern,
    /// The panels the new values changed, the chosen one among them.
    pub changed: Vec<String>,
}

/// A variant of `garment` (a dataset pattern of `garment_type`, which records its parameter
/// values) whose panel `panel` differs by [`LEAST_CHANGE_CM`] or more and no panel outside
/// `may_follow` (the panels allowed to change with it) changes: the template remade with the
/// values of the parameters that act on `panel`, and on no panel outside `may_follow`, drawn
/// again from their ranges by `rng`, and the garment's own values for the rest. `None` when the
/// template is unknown, does not remake the garment, has no such parameter, or no draw gives a
/// different, uncrossed panel.
pub fn variant_of(
    garment: &Pattern,
    garment_type: &str,
    panel: &str,
    may_follow: &[String],
    rng: &mut impl RngCore,
) -> Option<Variant> {
    let may_change = |name: &str| name == panel || may_follow.iter().any(|f| f == name);
    let mut base = template(garment_type)?;
    normalize_edge_loops(&mut base);
    let params = garment.parametrization.as_ref()?;
    let values: BTreeMap<String, ParameterValue> = params
        .parameters
        .iter()
        .map(|(name, p)| (name.clone(), p.value))
        .collect();
    let remade = remade_with(&base, &values)?;
    if farthest_moves(&remade, garment)
        .values()
        .any(|&d| d > REMADE_WITHIN_CM)
    {
        return None;
    }
    let redrawn: Vec<String> = params
        .parameters
        .iter()
        .filter(|(_, p)| {
            p.influence.iter().any(|i| i.panel == panel)
                && p.influence.iter().all(|i| may_change(&i.panel))
        })
        .map(|(name, _)| name.clone())
        .collect();
    if redrawn.is_empty() {
        return None;
    }
    for _ in 0..DRAWS {
        let drawn = draw_values(params, rng);
        let mut values = values.clone();
        for name in &redrawn {
            values.insert(name.clone(), drawn[name]);
        }
        let Some(pattern) = remade_with(&base, &values) else {
            continue;
        };
        let moves = farthest_moves(&pattern, garment);
        if moves.get(panel).copied().unwrap_or(0.0) < LEAST_CHANGE_CM
            || moves
                .iter()
                .any(|(name, d)| *d > CHANGED_CM && !may_change(name))
            || pattern.panels.values().any(|p| p.self_intersects())
        {
            continue;
        }
        let changed = moves
            .into_iter()
            .filter(|(_, d)| *d > CHANGED_CM)
            .map(|(name, _)| name)
            .collect();
        return Some(Variant { pattern, changed });
    }
    None
}

/// `base` (a template with normalized loops) with `values` applied.
fn remade_with(base: &Pattern, values: &BTreeMap<String, ParameterValue>) -> Option<Pattern> {
    let mut pattern = base.clone();
    apply_parameters(&mut pattern, values).ok()?;
    Some(pattern)
}

/// Per panel of `a`, how far (cm) its farthest vertex lies from the same vertex of `b`'s panel
/// of that name (infinite where `b` lacks the panel or it has other vertices).
fn farthest_moves(a: &Pattern, b: &Pattern) -> BTreeMap<String, f64> {
    a.panels
        .iter()
        .map(|(name, panel)| {
            let moved = b
                .panels
                .get(name)
                .filter(|other| other.vertices.len() == panel.vertices.len())
                .map_or(f64::INFINITY, |other| {
                    panel
                        .vertices
                        .iter()
                        .zip(&other.vertices)
                        .map(|(p, q)| p.distance(*q))
                        .fold(0.0, f64::max)
                });
            (name.clone(), moved)
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::sampling::sample;
    use rand_chacha::ChaCha8Rng;
    use rand_chacha::rand_core::SeedableRng;

    #[test]
    fn a_tee_s_sleeve_variant_changes_only_the_sleeve_and_the_panels_allowed_to_follow_it() {
        let tee = sample(&template("tee").unwrap(), 11).unwrap();
        let follow: Vec<String> = ["rfsleeve", "lbsleeve", "rbsleeve", "front", "back"]
            .map(String::from)
            .to_vec();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let variant = variant_of(&tee, "tee", "lfsleeve", &follow, &mut rng).unwrap();
        let moves = farthest_moves(&variant.pattern, &tee);
        assert!(moves["lfsleeve"] >= LEAST_CHANGE_CM, "{moves:?}");
        assert!(variant.changed.contains(&"lfsleeve".to_string()));
        for (name, moved) in &moves {
            if name != "lfsleeve" && !follow.contains(name) {
                assert!(*moved <= CHANGED_CM, "{name} moved {moved} cm");
            }
        }
        // With the sleeve alone allowed to change, the tee's parameters that act on it all act
        // on other panels too: no variant.
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        assert!(variant_of(&tee, "tee", "lfsleeve", &[], &mut rng).is_none());
    }

    #[test]
    fn a_garment_its_template_does_not_remake_gets_no_variant() {
        // The same tee and allowance as above, which has a variant, but for one front corner
        // moved by 1 cm.
        let mut tee = sample(&template("tee").unwrap(), 11).unwrap();
        let front = tee.panels.get_mut("front").unwrap();
        front.vertices[0].x += 1.0;
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let follow: Vec<String> = ["rfsleeve", "lbsleeve", "rbsleeve", "front", "back"]
            .map(String::from)
            .to_vec();
        assert!(variant_of(&tee, "tee", "lfsleeve", &follow, &mut rng).is_none());
        assert!(variant_of(&tee, "no such type", "lfsleeve", &follow, &mut rng).is_none());
    }
}
