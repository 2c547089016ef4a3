//! Writes real share links, and the design JSON inside them, for a few garment templates into
//! the corpus directory given as the only argument.

use std::path::PathBuf;

use design::{Design, Edit, Instruction, interpret};
use pattern::templates::template;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let dir = PathBuf::from(std::env::args().nth(1).ok_or("usage: seed_corpus DIR")?);
    std::fs::create_dir_all(&dir)?;
    for (name, prompt) in [
        ("tee", "no sleeves, add a hood"),
        ("skirt_2_panels", "with a waistband"),
        ("jumpsuit", "make it a dress without sleeves"),
    ] {
        let pattern = template(name).ok_or("a bundled template")?;
        let mut d = Design::new(name, Instruction::all_text(), pattern);
        d.history.push(Edit::Prompt {
            text: prompt.into(),
            operations: interpret(prompt).operations,
            reshapes: interpret(prompt).reshapes,
        });
        d.history.push(Edit::Sketch {
            slot: 0,
            strokes: vec![[0.5, 0.0, 0.0], [0.0, 0.5, 0.0], [-0.5, -0.5, 1.0]],
        });
        d.history.push(Edit::Toggle { slot: 7, on: false });
        d.history.undo();
        std::fs::write(dir.join(format!("{name}.link")), design::encode(&d))?;
        std::fs::write(dir.join(format!("{name}.json")), serde_json::to_vec(&d)?)?;
    }
    Ok(())
}
