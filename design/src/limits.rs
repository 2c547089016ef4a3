//! What a design from outside (a share link) may hold: sizes, slot indices, finite numbers
//! in sane ranges and a valid pattern. Everything is checked before anything is computed
//! from it, so no later step can run long or fail on a hostile design.

use pattern::classes::PANEL_CLASS_COUNT;
use pattern::validation::{Severity, validate};
use pattern::{Curve, Panel, Pattern};

use crate::document::{DESIGN_VERSION, Design};
use crate::edit::Edit;
use crate::garment_types::garment_slots;
use crate::instruction::{Instruction, SlotState};
use crate::operation::SlotOperation;
use crate::reshape::{Change, Reshape};
use crate::sketch::SketchFrame;

/// The most edits a design may hold.
pub const MAX_EDITS: usize = 1000;
/// The most operations one prompt edit may hold.
pub const MAX_OPERATIONS: usize = 256;
/// The most characters of one prompt's text.
pub const MAX_PROMPT_CHARS: usize = 1000;
/// The most characters of the design's source label, and of a panel name or label.
pub const MAX_NAME_CHARS: usize = 200;
/// The most stroke steps of one sketch.
pub const MAX_STROKE_STEPS: usize = 1024;
/// The most stroke steps in the whole design.
pub const MAX_TOTAL_STROKE_STEPS: usize = 16_384;
/// The largest stroke offset, in the sketch's unit box.
pub const MAX_STROKE_OFFSET: f32 = 4.0;
/// The sizes (cm across) a sketch may be drawn at.
pub const SKETCH_EXTENT_CM: std::ops::RangeInclusive<f32> = 0.5..=500.0;
/// How far (cm) from its panel's origin a sketch's centre may lie.
pub const MAX_SKETCH_CENTRE_CM: f32 = 1000.0;
/// The most panels of a pattern.
pub const MAX_PANELS: usize = 64;
/// The most vertices, and the most edges, of one panel.
pub const MAX_PANEL_EDGES: usize = 256;
/// The most stitches of a pattern.
pub const MAX_STITCHES: usize = 1024;
/// The largest coordinate, translation or arc radius, in cm.
pub const MAX_COORDINATE_CM: f64 = 10_000.0;
/// The largest relative Bezier control coordinate.
pub const MAX_RELATIVE_CONTROL: f64 = 100.0;
/// The largest rotation angle, in degrees.
pub const MAX_ANGLE_DEGREES: f64 = 3600.0;

/// Checks a design against every limit above and validates its pattern; the error says
/// what is wrong and where.
pub fn check_design(design: &Design) -> Result<(), String> {
    if design.version != DESIGN_VERSION {
        return Err(format!(
            "document version {} is not {DESIGN_VERSION}",
            design.version
        ));
    }
    check_name("source", &design.source)?;
    let mut strokes = 0;
    check_instruction(&design.initial, &mut strokes).map_err(|e| format!("initial: {e}"))?;
    let edits = &design.history.edits;
    if edits.len() > MAX_EDITS {
        return Err(format!(
            "{} edits, at most {MAX_EDITS} are allowed",
            edits.len()
        ));
    }
    if design.history.cursor > edits.len() {
        return Err(format!(
            "history cursor {} is past its {} edits",
            design.history.cursor,
            edits.len()
        ));
    }
    for (i, edit) in edits.iter().enumerate() {
        check_edit(edit, &mut strokes).map_err(|e| format!("edit {i}: {e}"))?;
    }
    check_pattern(&design.pattern).map_err(|e| format!("pattern: {e}"))
}

fn check_name(what: &str, text: &str) -> Result<(), String> {
    check_text(what, text, MAX_NAME_CHARS)
}

fn check_text(what: &str, text: &str, max: usize) -> Result<(), String> {
    let count = text.chars().count();
    if count > max {
        return Err(format!("{what} has {count} characters, at most {max}"));
    }
    if text.chars().any(char::is_control) {
        return Err(format!("{what} holds control characters"));
    }
    Ok(())
}

fn check_slot(slot: usize) -> Result<(), String> {
    if slot < PANEL_CLASS_COUNT {
        Ok(())
    } else {
        Err(format!(
            "slot {slot} does not exist (there are {PANEL_CLASS_COUNT})"
        ))
    }
}

fn check_sketch(
    steps: &[[f32; 3]],
    frame: Option<&SketchFrame>,
    total: &mut usize,
) -> Result<(), String> {
    if let Some(frame) = frame {
        let extent = frame.extent_cm;
        if !SKETCH_EXTENT_CM.contains(&extent) {
            return Err(format!(
                "a sketch drawn {extent} cm across, not between {} and {} cm",
                SKETCH_EXTENT_CM.start(),
                SKETCH_EXTENT_CM.end()
            ));
        }
        if frame
            .centre_cm
            .iter()
            .any(|c| !c.is_finite() || c.abs() > MAX_SKETCH_CENTRE_CM)
        {
            return Err(format!(
                "a sketch centred at {:?} cm, more than {MAX_SKETCH_CENTRE_CM} cm out",
                frame.centre_cm
            ));
        }
    }
    if steps.len() > MAX_STROKE_STEPS {
        return Err(format!(
            "a sketch of {} steps, at most {MAX_STROKE_STEPS}",
            steps.len()
        ));
    }
    *total += steps.len();
    if *total > MAX_TOTAL_STROKE_STEPS {
        return Err(format!(
            "more than {MAX_TOTAL_STROKE_STEPS} sketch steps in all"
        ));
    }
    for (i, &[dx, dy, pen]) in steps.iter().enumerate() {
        let offset_fits = |v: f32| v.is_finite() && v.abs() <= MAX_STROKE_OFFSET;
        if !offset_fits(dx) || !offset_fits(dy) {
            return Err(format!("sketch step {i} moves by ({dx}, {dy})"));
        }
        if pen != 0.0 && pen != 1.0 {
            return Err(format!("sketch step {i} has pen {pen}, not 0 or 1"));
        }
    }
    Ok(())
}

fn check_instruction(instruction: &Instruction, strokes: &mut usize) -> Result<(), String> {
    if instruction.slots.len() != PANEL_CLASS_COUNT {
        return Err(format!(
            "{} slots instead of {PANEL_CLASS_COUNT}",
            instruction.slots.len()
        ));
    }
    for (slot, state) in instruction.slots.iter().enumerate() {
        if let SlotState::Sketch(sketch) = state {
            check_sketch(&sketch.steps, sketch.frame.as_ref(), strokes)
                .map_err(|e| format!("slot {slot}: {e}"))?;
        }
    }
    check_reshapes(&instruction.reshapes)
}

/// The most reshapes one instruction or prompt may carry.
pub const MAX_RESHAPES: usize = 64;

/// The longest change of length a reshape may ask for, in cm either way.
pub const MAX_RESHAPE_CM: f64 = 200.0;

/// The range of hem factors a reshape may ask for: those the panels can be given.
pub use pattern::reshape::HEM_FACTORS;

fn check_reshapes(reshapes: &[Reshape]) -> Result<(), String> {
    if reshapes.len() > MAX_RESHAPES {
        return Err(format!(
            "{} reshapes, at most {MAX_RESHAPES}",
            reshapes.len()
        ));
    }
    reshapes.iter().try_for_each(|r| match r.change {
        Change::LengthBy(cm) if !cm.is_finite() || cm.abs() > MAX_RESHAPE_CM => Err(format!(
            "a length change of {cm} cm, at most {MAX_RESHAPE_CM} either way"
        )),
        Change::HemWiderBy(cm) if !cm.is_finite() || cm.abs() > MAX_RESHAPE_CM => Err(format!(
            "a hem change of {cm} cm, at most {MAX_RESHAPE_CM} either way"
        )),
        Change::HemBy(f) if !HEM_FACTORS.contains(&f) => Err(format!(
            "a hem {f} times as wide, between {} and {}",
            HEM_FACTORS.start(),
            HEM_FACTORS.end()
        )),
        _ => Ok(()),
    })
}

fn check_edit(edit: &Edit, strokes: &mut usize) -> Result<(), String> {
    match edit {
        Edit::Toggle { slot, .. } | Edit::ClearSketch { slot } => check_slot(*slot),
        Edit::Sketch {
            slot,
            strokes: steps,
            frame,
        } => {
            check_slot(*slot)?;
            check_sketch(steps, frame.as_ref(), strokes)
        }
        Edit::Prompt {
            text,
            operations,
            reshapes,
        } => {
            check_text("the prompt", text, MAX_PROMPT_CHARS)?;
            check_reshapes(reshapes)?;
            if operations.len() > MAX_OPERATIONS {
                return Err(format!(
                    "{} operations, at most {MAX_OPERATIONS}",
                    operations.len()
                ));
            }
            operations.iter().try_for_each(|op| match op {
                SlotOperation::Add(slot) | SlotOperation::Remove(slot) => check_slot(*slot),
                SlotOperation::Garment(name) if garment_slots(name).is_some() => Ok(()),
                SlotOperation::Garment(name) => Err(format!("unknown garment type {name:?}")),
            })
        }
    }
}

fn check_pattern(pattern: &Pattern) -> Result<(), String> {
    if pattern.panels.is_empty() || pattern.panels.len() > MAX_PANELS {
        return Err(format!(
            "{} panels, a pattern has 1 to {MAX_PANELS}",
            pattern.panels.len()
        ));
    }
    let order = pattern.panel_order.iter().flatten();
    if order.clone().count() > MAX_PANELS {
        return Err(format!("panel order names more than {MAX_PANELS} panels"));
    }
    for name in order {
        check_name("a panel order entry", name)?;
    }
    for (name, panel) in &pattern.panels {
        check_name("a panel name", name)?;
        check_panel(panel).map_err(|e| format!("panel {name:?}: {e}"))?;
    }
    if pattern.stitches.len() > MAX_STITCHES {
        return Err(format!(
            "{} stitches, at most {MAX_STITCHES}",
            pattern.stitches.len()
        ));
    }
    for stitch in &pattern.stitches {
        for side in &stitch.sides {
            check_name("a stitched panel's name", &side.panel)?;
        }
        if let Some(kind) = &stitch.kind {
            check_name("a stitch kind", kind)?;
        }
    }
    match validate(pattern)
        .into_iter()
        .find(|p| p.severity == Severity::Error)
    {
        Some(problem) => Err(problem.message),
        None => Ok(()),
    }
}

fn check_panel(panel: &Panel) -> Result<(), String> {
    if panel.vertices.len() > MAX_PANEL_EDGES || panel.edges.len() > MAX_PANEL_EDGES {
        return Err(format!(
            "{} vertices and {} edges, at most {MAX_PANEL_EDGES} of each",
            panel.vertices.len(),
            panel.edges.len()
        ));
    }
    let within = |v: f64, max: f64| v.is_finite() && v.abs() <= max;
    let cm = |v: f64| within(v, MAX_COORDINATE_CM);
    let relative =
        |x: f64, y: f64| within(x, MAX_RELATIVE_CONTROL) && within(y, MAX_RELATIVE_CONTROL);
    if !panel.vertices.iter().all(|p| cm(p.x) && cm(p.y)) {
        return Err(format!(
            "a vertex lies outside ±{MAX_COORDINATE_CM} cm or is not a number"
        ));
    }
    if !panel.translation.iter().all(|&v| cm(v)) {
        return Err(format!(
            "its translation lies outside ±{MAX_COORDINATE_CM} cm or is not a number"
        ));
    }
    if !panel.rotation.iter().all(|&v| within(v, MAX_ANGLE_DEGREES)) {
        return Err(format!(
            "its rotation exceeds ±{MAX_ANGLE_DEGREES}° or is not a number"
        ));
    }
    if let Some(label) = &panel.label {
        check_name("its label", label)?;
    }
    for (i, edge) in panel.edges.iter().enumerate() {
        let fits = match edge.curve {
            Curve::Straight => true,
            Curve::Quadratic { control: c } => relative(c.x, c.y),
            Curve::Cubic {
                control1: a,
                control2: b,
            } => relative(a.x, a.y) && relative(b.x, b.y),
            Curve::Arc { radius, .. } => cm(radius),
        };
        if !fits {
            return Err(format!("edge {i} has a curve out of range"));
        }
        if let Some(label) = &edge.label {
            check_name(&format!("edge {i}'s label"), label)?;
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use pattern::templates::template;

    fn design() -> Design {
        Design::new("tee", Instruction::all_text(), template("tee").unwrap())
    }

    fn reason(edit: impl FnOnce(&mut Design)) -> String {
        let mut d = design();
        edit(&mut d);
        check_design(&d).unwrap_err()
    }

    #[test]
    fn a_real_design_passes() {
        let mut d = design();
        d.history.push(Edit::Sketch {
            slot: 3,
            strokes: vec![[0.5, -0.25, 0.0], [-0.5, 0.25, 1.0]],
            frame: Some(SketchFrame {
                centre_cm: [0.0, -40.0],
                extent_cm: 60.0,
            }),
        });
        d.history.push(Edit::Prompt {
            text: "make it a dress".into(),
            operations: vec![SlotOperation::Garment("dress".into())],
            reshapes: Vec::new(),
        });
        assert_eq!(check_design(&d), Ok(()));
    }

    #[test]
    fn bad_edits_are_named() {
        let r = reason(|d| d.history.push(Edit::Toggle { slot: 23, on: true }));
        assert_eq!(r, "edit 0: slot 23 does not exist (there are 23)");
        let r = reason(|d| {
            d.history.push(Edit::Sketch {
                slot: 1,
                strokes: vec![[f32::NAN, 0.0, 1.0]],
                frame: None,
            })
        });
        assert!(r.starts_with("edit 0: sketch step 0 moves"), "{r}");
        let r = reason(|d| {
            d.history.push(Edit::Sketch {
                slot: 1,
                strokes: vec![[0.5, 0.0, 1.0]],
                frame: Some(SketchFrame {
                    centre_cm: [0.0, 0.0],
                    extent_cm: 0.0,
                }),
            })
        });
        assert_eq!(
            r,
            "edit 0: a sketch drawn 0 cm across, not between 0.5 and 500 cm"
        );
        let r = reason(|d| {
            d.history.push(Edit::Prompt {
                text: "x".into(),
                operations: vec![SlotOperation::Garment("kilt".into())],
                reshapes: Vec::new(),
            })
        });
        assert_eq!(r, "edit 0: unknown garment type \"kilt\"");
        let r = reason(|d| {
            d.history.push(Edit::Prompt {
                text: "x".into(),
                operations: Vec::new(),
                reshapes: vec![crate::reshape::Reshape {
                    part: None,
                    change: crate::reshape::Change::LengthBy(1e6),
                }],
            })
        });
        assert!(
            r.starts_with("edit 0: a length change of 1000000 cm"),
            "{r}"
        );
        let r = reason(|d| {
            d.history.push(Edit::Prompt {
                text: "x".into(),
                operations: Vec::new(),
                reshapes: vec![crate::reshape::Reshape {
                    part: None,
                    change: crate::reshape::Change::HemBy(9.0),
                }],
            })
        });
        assert!(r.starts_with("edit 0: a hem 9 times as wide"), "{r}");
        let r = reason(|d| d.history.cursor = 1);
        assert_eq!(r, "history cursor 1 is past its 0 edits");
        let r = reason(|d| {
            d.initial.slots.pop();
        });
        assert_eq!(r, "initial: 22 slots instead of 23");
        let r = reason(|d| d.source = "a\u{7}b".into());
        assert_eq!(r, "source holds control characters");
    }

    #[test]
    fn bad_patterns_are_named() {
        let r = reason(|d| {
            let panel = d.pattern.panels.values_mut().next().unwrap();
            panel.vertices[0].x = 1e9;
        });
        assert!(r.contains("a vertex lies outside"), "{r}");
        let r = reason(|d| {
            let panel = d.pattern.panels.values_mut().next().unwrap();
            panel.edges[0].endpoints[1] += 1;
        });
        assert_eq!(r, "pattern: panel \"back\" edge 0: vertex 8 does not exist");
        let r = reason(|d| d.pattern.panels.clear());
        assert_eq!(r, "pattern: 0 panels, a pattern has 1 to 64");
    }
}
