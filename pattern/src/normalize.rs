//! Edge-loop normalization (the template spec's `normalized_edge_loops` convention): every loop
//! runs counter-clockwise and starts at the vertex nearest the panel's lower-left corner.

use kurbo::{Point, Vec2};
use serde_json::json;

use crate::panel::Panel;
use crate::parameters::{EdgeIds, EdgeTarget, Influence};
use crate::pattern::Pattern;
use crate::rotation::euler_xyz_to_matrix;
use crate::rotation::{matrix_to_euler_xyz, multiply};

/// A half turn about the panel's y axis: it maps (x, y, 0) to (-x, y, 0).
const HALF_TURN_ABOUT_Y: [[f64; 3]; 3] = [[-1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, -1.0]];

/// Normalizes every panel's loop and renumbers edges in stitches, parameters and constraints.
///
/// A clockwise panel is mirrored (x → −x) and given a half turn about its y axis, so every
/// point keeps its 3D position. Sets the `normalized_edge_loops` property.
pub fn normalize_edge_loops(pattern: &mut Pattern) {
    let names: Vec<String> = pattern.panels.keys().cloned().collect();
    for name in names {
        let panel = pattern
            .panels
            .get_mut(&name)
            .expect("name comes from the map");
        let mirrored = panel.signed_area() < 0.0;
        if mirrored {
            mirror(panel);
        }
        let shift = lower_left_edge(panel);
        panel.edges.rotate_left(shift);
        let n = panel.edges.len();
        let renumber = |old: usize| (old + n - shift) % n;
        for stitch in &mut pattern.stitches {
            for side in stitch.sides.iter_mut().filter(|s| s.panel == name) {
                side.edge = renumber(side.edge);
            }
        }
        if let Some(params) = &mut pattern.parametrization {
            let lists = params
                .parameters
                .values_mut()
                .map(|p| &mut p.influence)
                .chain(
                    params
                        .constraints
                        .iter_mut()
                        .flatten()
                        .map(|(_, c)| &mut c.influence),
                );
            for influence in lists {
                update_influence(influence, &name, mirrored, renumber);
            }
        }
    }
    pattern
        .properties
        .insert("normalized_edge_loops".into(), json!(true));
}

/// Mirrors a panel in x while keeping its 3D placement.
fn mirror(panel: &mut Panel) {
    for v in &mut panel.vertices {
        v.x = -v.x;
    }
    for e in &mut panel.edges {
        e.curve = e.curve.mirrored();
    }
    let r = multiply(&euler_xyz_to_matrix(panel.rotation), &HALF_TURN_ABOUT_Y);
    panel.rotation = matrix_to_euler_xyz(&r);
}

/// The index of the edge that starts nearest the lower-left corner of the vertices' box.
pub(crate) fn lower_left_edge(panel: &Panel) -> usize {
    let starts = panel.loop_points();
    let corner = starts
        .iter()
        .fold(Point::new(f64::INFINITY, f64::INFINITY), |c, p| {
            Point::new(c.x.min(p.x), c.y.min(p.y))
        });
    (0..starts.len())
        .min_by(|&a, &b| {
            let da = (starts[a] - corner).hypot2();
            let db = (starts[b] - corner).hypot2();
            da.total_cmp(&db)
        })
        .unwrap_or(0)
}

fn update_influence(
    list: &mut [Influence],
    panel: &str,
    mirrored: bool,
    renumber: impl Fn(usize) -> usize,
) {
    for influence in list.iter_mut().filter(|i| i.panel == panel) {
        for target in &mut influence.edges {
            match target {
                EdgeTarget::Curve(id) => *id = renumber(*id),
                EdgeTarget::Extend(ext) => {
                    match &mut ext.ids {
                        EdgeIds::Single(id) => *id = renumber(*id),
                        EdgeIds::Chain(ids) => ids.iter_mut().for_each(|id| *id = renumber(*id)),
                    }
                    if mirrored {
                        ext.along = ext.along.map(|a| Vec2::new(-a.x, a.y));
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::templates::{TEMPLATES, template};

    #[test]
    fn every_template_loop_becomes_counter_clockwise_from_lower_left() {
        for (name, _) in TEMPLATES {
            let mut t = template(name).unwrap();
            normalize_edge_loops(&mut t);
            for (panel_name, panel) in &t.panels {
                assert!(panel.signed_area() > 0.0, "{name}/{panel_name}");
                assert_eq!(lower_left_edge(panel), 0, "{name}/{panel_name}");
            }
        }
    }

    #[test]
    fn normalizing_keeps_every_point_in_3d_and_every_stitched_length() {
        let original = template("tee").unwrap();
        assert!(original.panels["back"].signed_area() < 0.0);
        let mut t = original.clone();
        normalize_edge_loops(&mut t);
        for (name, before) in &original.panels {
            let after = &t.panels[name];
            for (v0, v1) in before.vertices.iter().zip(&after.vertices) {
                let (p0, p1) = (before.point_3d(*v0), after.point_3d(*v1));
                assert!(
                    p0.iter().zip(p1).all(|(a, b)| (a - b).abs() < 1e-9),
                    "{name}"
                );
            }
        }
        for (s0, s1) in original.stitches.iter().zip(&t.stitches) {
            for (a, b) in s0.sides.iter().zip(&s1.sides) {
                let l0 = original.panels[&a.panel].edge_length(a.edge);
                let l1 = t.panels[&b.panel].edge_length(b.edge);
                assert!((l0 - l1).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn normalizing_twice_changes_nothing_more() {
        let mut once = template("skirt_4_panels").unwrap();
        normalize_edge_loops(&mut once);
        let mut twice = once.clone();
        normalize_edge_loops(&mut twice);
        assert_eq!(once, twice);
    }
}
