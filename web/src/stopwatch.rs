//! Where the page's time goes: each step of a prediction or an edit becomes a User Timing
//! measure on the browser's performance timeline, `pt:<task>:<step>`, and the whole task
//! `pt:<task>`, so that DevTools and the benchmark (`tests/examples/page_bench.rs`) read the same
//! table. Times are the timeline's milliseconds (`performance.now()`). The network worker times
//! its steps the same way and sends them as [`Lap`]s, which the page puts on its own timeline.

use std::cell::{Cell, RefCell};
use std::fmt::Display;

use js_sys::{Function, Object, Reflect};
use wasm_bindgen::{JsCast, JsValue};

use crate::worker_protocol::Lap;

/// A stopwatch over one task whose laps are recorded as they end.
pub struct Stopwatch {
    task: &'static str,
    started: f64,
    last: Cell<f64>,
    laps: RefCell<Vec<Lap>>,
}

impl Stopwatch {
    /// Starts timing `task` (`prediction`, `edit`) now.
    pub fn start(task: &'static str) -> Self {
        let now = now();
        Self {
            task,
            started: now,
            last: Cell::new(now),
            laps: RefCell::new(Vec::new()),
        }
    }

    /// Records the step that ends now, timed from the end of the previous one.
    pub fn lap(&self, step: impl Display) {
        let now = now();
        let step = step.to_string();
        measure(&format!("pt:{}:{step}", self.task), self.last.get(), now);
        let origin = time_origin();
        self.laps.borrow_mut().push(Lap {
            step,
            start: origin + self.last.get(),
            end: origin + now,
        });
        self.last.set(now);
    }

    /// The laps so far, in milliseconds since the Unix epoch, to send to the page.
    pub fn laps(&self) -> Vec<Lap> {
        self.laps.borrow().clone()
    }

    /// Records the laps another thread (the network worker) timed for this task, and the time
    /// between them and this thread's steps as the step `handover`.
    pub fn absorb(&self, laps: &[Lap], handover: &str) {
        let origin = time_origin();
        let mut inside = 0.0;
        for lap in laps {
            let name = format!("pt:{}:{}", self.task, lap.step);
            measure(&name, lap.start - origin, lap.end - origin);
            inside += lap.end - lap.start;
        }
        let now = now();
        let outside = (now - self.last.get() - inside).max(0.0);
        measure(&format!("pt:{}:{handover}", self.task), now - outside, now);
        self.last.set(now);
    }

    /// Records the whole task, from its start until now.
    pub fn finish(self) {
        measure(&format!("pt:{}", self.task), self.started, now());
    }
}

/// Runs `work`, recording it as the measure `pt:<name>` (drawing steps: `draw:pattern sheet`).
pub fn timed<T>(name: &str, work: impl FnOnce() -> T) -> T {
    let started = now();
    let result = work();
    measure(&format!("pt:{name}"), started, now());
    result
}

/// The page's `performance` object (the window's, or a worker's).
fn performance() -> Option<JsValue> {
    Reflect::get(&js_sys::global(), &"performance".into())
        .ok()
        .filter(|p| !p.is_undefined())
}

/// Milliseconds on the performance timeline, or 0 where there is none.
pub fn now() -> f64 {
    performance()
        .and_then(|p| p.dyn_into::<web_sys::Performance>().ok())
        .map_or(0.0, |p| p.now())
}

/// `performance.timeOrigin`: when this thread's timeline starts, in ms since the Unix epoch.
fn time_origin() -> f64 {
    performance()
        .and_then(|p| Reflect::get(&p, &"timeOrigin".into()).ok())
        .and_then(|t| t.as_f64())
        .unwrap_or(0.0)
}

/// `performance.measure(name, { start, end })`; a browser without User Timing records nothing.
fn measure(name: &str, start: f64, end: f64) {
    let Some(performance) = performance() else {
        return;
    };
    let options = Object::new();
    let _ = Reflect::set(&options, &"start".into(), &start.into());
    let _ = Reflect::set(&options, &"end".into(), &end.into());
    if let Ok(measure) = Reflect::get(&performance, &"measure".into())
        && let Ok(measure) = measure.dyn_into::<Function>()
    {
        let _ = measure.call2(&performance, &name.into(), &options);
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    wasm_bindgen_test_configure!(run_in_browser);

    fn measures_named(prefix: &str) -> Vec<(String, f64)> {
        let performance: web_sys::Performance = performance().unwrap().dyn_into().unwrap();
        performance
            .get_entries_by_type("measure")
            .iter()
            .filter_map(|entry| {
                let name = Reflect::get(&entry, &"name".into()).ok()?.as_string()?;
                let duration = Reflect::get(&entry, &"duration".into()).ok()?.as_f64()?;
                name.starts_with(prefix).then_some((name, duration))
            })
            .collect()
    }

    #[wasm_bindgen_test]
    async fn laps_and_the_whole_task_land_on_the_timeline_and_the_whole_holds_its_laps() {
        let watch = Stopwatch::start("test-task");
        crate::browser::sleep_ms(30).await;
        watch.lap("first");
        crate::browser::sleep_ms(20).await;
        watch.lap(format_args!("second {}", 2));
        watch.finish();
        let mut measures = measures_named("pt:test-task");
        measures.sort_by(|a, b| a.0.cmp(&b.0));
        let names: Vec<&str> = measures.iter().map(|(n, _)| n.as_str()).collect();
        assert_eq!(
            names,
            [
                "pt:test-task",
                "pt:test-task:first",
                "pt:test-task:second 2"
            ]
        );
        let (whole, first, second) = (measures[0].1, measures[1].1, measures[2].1);
        assert!(first >= 29.0 && second >= 19.0, "{measures:?}");
        assert!(whole >= first + second - 0.5, "{measures:?}");
    }
}
