//! The training examples of a run held in memory, and the random batches drawn from them: each
//! epoch is a seeded permutation, each example gets a fresh random subset of its cloud and a
//! random prompt (see [`PromptMixing`]), a share of them a part transplant first (see
//! [`crate::transplant`]) and a share a scan-like cloud (see [`crate::scan_like`]). Everything random derives from the run's seed and the step, so a
//! resumed run draws the same batches as an uninterrupted one.

use std::path::Path;

use burn::tensor::Device;
use glam::{Quat, Vec3};
use model::unit_frame::FRAME_SCALE_CM;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use crate::batch::{Batch, TrainingExample};
use crate::example_loader::{LoadError, load_example, load_point_origins, split_items};
use crate::prompt_mixing::PromptMixing;
use crate::scan_like::{ScanLikeParams, scan_like};
use crate::transplant::{PART_GROUPS, PointOrigins, put_on, take_off};
use model::network::PersonalTailorConfig;

/// Points kept per example in memory; each batch draws `config.points` of them.
pub const STORED_POINTS: usize = 4096;

/// The examples of one split, with their full clouds.
#[derive(Clone, Debug)]
pub struct TrainingSet {
    /// The examples, their clouds of [`STORED_POINTS`] points.
    pub examples: Vec<TrainingExample>,
    /// Each example's point origins; transplants need them, so none are made unless every
    /// example has its own.
    pub origins: Vec<PointOrigins>,
    /// Share of training examples given a part transplant.
    pub transplant_share: f32,
    /// Share of training examples whose cloud is made scan-like, and how.
    pub scan_like: (f32, ScanLikeParams),
}

/// A uniform value in `[0, 1)` from 24 random bits.
pub fn uniform(rng: &mut ChaCha8Rng) -> f32 {
    (rng.next_u32() >> 8) as f32 / (1u32 << 24) as f32
}

impl TrainingSet {
    /// Loads split `name` of the dataset in `data_dir` for a network of `config`.
    pub fn load(
        data_dir: &Path,
        name: &str,
        config: &PersonalTailorConfig,
    ) -> Result<Self, LoadError> {
        let stored = config.clone().with_points(STORED_POINTS);
        let dirs = split_items(data_dir, name)?;
        Ok(Self {
            examples: dirs
                .iter()
                .map(|dir| load_example(dir, &stored))
                .collect::<Result<_, _>>()?,
            origins: dirs
                .iter()
                .map(|dir| load_point_origins(dir, &stored))
                .collect::<Result<_, _>>()?,
            transplant_share: 0.0,
            scan_like: (0.0, ScanLikeParams::default()),
        })
    }

    /// This set and `other`'s examples together.
    pub fn pooled_with(mut self, other: TrainingSet) -> Self {
        self.examples.extend(other.examples);
        self.origins.extend(other.origins);
        self
    }

    /// This set with `share` of its training examples given a part transplant.
    pub fn with_transplant_share(self, share: f32) -> Self {
        Self {
            transplant_share: share,
            ..self
        }
    }

    /// This set with `share` of its training examples given scan-like clouds made by `params`.
    pub fn with_scan_like(self, share: f32, params: ScanLikeParams) -> Self {
        Self {
            scan_like: (share, params),
            ..self
        }
    }

    /// Example `index` with a part group taken off or another example's put on, for a
    /// `transplant_share` of draws, with its point origins; `None` for the others and where no
    /// transplant fits.
    fn transplanted(
        &self,
        index: usize,
        rng: &mut ChaCha8Rng,
    ) -> Option<(TrainingExample, PointOrigins)> {
        let origins = self.origins.get(index)?;
        if self.origins.len() != self.examples.len()
            || self.transplant_share <= 0.0
            || uniform(rng) >= self.transplant_share
        {
            return None;
        }
        let example = &self.examples[index];
        let choices: Vec<(usize, bool)> = PART_GROUPS
            .iter()
            .enumerate()
            .filter_map(|(g, group)| {
                let puts_on = group.fits(example);
                (puts_on || group.removable_from(example)).then_some((g, puts_on))
            })
            .collect();
        let pick = |len: usize, rng: &mut ChaCha8Rng| (rng.next_u64() % len.max(1) as u64) as usize;
        let &(g, puts_on) = choices.get(pick(choices.len(), rng))?;
        let group = &PART_GROUPS[g];
        if !puts_on {
            return Some(take_off(example, origins, group));
        }
        let donors: Vec<usize> = (0..self.examples.len())
            .filter(|&i| group.worn_by(&self.examples[i]))
            .collect();
        let &donor = donors.get(pick(donors.len(), rng))?;
        let donor = (&self.examples[donor], self.origins.get(donor)?);
        Some(put_on((example, origins), donor, group))
    }

    /// `example` with a scan-like cloud for a `scan_like` share of draws (when its point
    /// origins are known): the cloud re-centred on its new centroid, the target placements
    /// turned and moved with it.
    fn scan_like_draw(
        &self,
        example: TrainingExample,
        origins: Option<&PointOrigins>,
        rng: &mut ChaCha8Rng,
    ) -> TrainingExample {
        let (share, params) = &self.scan_like;
        let Some(origins) = origins else {
            return example;
        };
        if *share <= 0.0
            || uniform(rng) >= *share
            || origins.slots.len() * 3 != example.points.len()
        {
            return example;
        }
        let cm: Vec<[f32; 3]> = example
            .points
            .as_chunks::<3>()
            .0
            .iter()
            .map(|p| p.map(|v| v * FRAME_SCALE_CM))
            .collect();
        let scan = scan_like(&cm, &origins.slots, params, rng);
        let count = scan.points.len().max(1) as f32;
        let centroid = scan
            .points
            .iter()
            .fold(Vec3::ZERO, |sum, &p| sum + Vec3::from(p))
            / count;
        let mut out = example;
        out.points = scan
            .points
            .iter()
            .flat_map(|&p| ((Vec3::from(p) - centroid) / FRAME_SCALE_CM).to_array())
            .collect();
        for t in out.translations.chunks_exact_mut(3) {
            let moved = scan.rotation * Vec3::new(t[0], t[1], t[2]) - centroid / FRAME_SCALE_CM;
            t.copy_from_slice(&moved.to_array());
        }
        for q in out.rotations.chunks_exact_mut(4) {
            let turned = (scan.rotation * Quat::from_xyzw(q[0], q[1], q[2], q[3])).normalize();
            let turned = if turned.w < 0.0 { -turned } else { turned };
            q.copy_from_slice(&turned.to_array());
        }
        out
    }

    /// The example order of `epoch`.
    pub fn epoch_order(&self, seed: u64, epoch: usize) -> Vec<usize> {
        let mut rng = ChaCha8Rng::seed_from_u64(seed ^ (epoch as u64).wrapping_mul(0x9E37_79B9));
        let mut order: Vec<usize> = (0..self.examples.len()).collect();
        for i in (1..order.len()).rev() {
            let j = (rng.next_u64() % (i as u64 + 1)) as usize;
            order.swap(i, j);
        }
        order
    }

    /// The indices of batch `step` (0-based) of `size` examples.
    pub fn batch_indices(&self, seed: u64, step: usize, size: usize) -> Vec<usize> {
        let count = self.examples.len();
        (step * size..(step + 1) * size)
            .map(|at| {
                let (epoch, within) = (at / count, at % count);
                self.epoch_order(seed, epoch)[within]
            })
            .collect()
    }

    /// Training batch `step` on `device`: random clouds and prompts, reproducible from
    /// `seed` and `step`.
    pub fn batch(
        &self,
        seed: u64,
        step: usize,
        size: usize,
        mixing: &PromptMixing,
        config: &PersonalTailorConfig,
        device: &Device,
    ) -> Batch {
        let mut rng = ChaCha8Rng::seed_from_u64(seed.wrapping_add(1 + step as u64));
        let examples: Vec<TrainingExample> = self
            .batch_indices(seed, step, size)
            .into_iter()
            .map(|index| {
                let (source, origins) = match self.transplanted(index, &mut rng) {
                    Some((example, origins)) => (example, Some(origins)),
                    None => (
                        self.examples[index].clone(),
                        self.origins.get(index).cloned(),
                    ),
                };
                let source = self.scan_like_draw(source, origins.as_ref(), &mut rng);
                let mut random = || uniform(&mut rng);
                let mut example = mixing.apply(&source, &mut random);
                example.points = random_subset(&example.points, config.points, &mut rng);
                example
            })
            .collect();
        Batch::from_examples(&examples, config, device)
    }

    /// Examples `range` with evenly chosen clouds, for validation: their own panels prompted by
    /// text, or every slot when `ask_all`.
    pub fn fixed_batch(
        &self,
        range: std::ops::Range<usize>,
        ask_all: bool,
        config: &PersonalTailorConfig,
        device: &Device,
    ) -> Batch {
        let examples: Vec<TrainingExample> = self.examples[range]
            .iter()
            .map(|e| {
                let mut example = e.clone();
                example.points = crate::example_loader::resample_points(&e.points, config.points);
                if ask_all {
                    example.active = vec![true; example.active.len()];
                }
                example
            })
            .collect();
        Batch::from_examples(&examples, config, device)
    }
}

/// `count` points of the unit-frame cloud `points` chosen at random without repetition. They
/// stay in the full cloud's frame, which the targets are in: a random half of a dense cloud
/// has almost the same centroid, so `Normalization::fit` at inference gives nearly that frame.
fn random_subset(points: &[f32], count: usize, rng: &mut ChaCha8Rng) -> Vec<f32> {
    let total = points.len() / 3;
    if total <= count {
        return crate::example_loader::resample_points(points, count);
    }
    let mut order: Vec<usize> = (0..total).collect();
    for i in 0..count {
        let j = i + (rng.next_u64() % (total - i) as u64) as usize;
        order.swap(i, j);
    }
    order[..count]
        .iter()
        .flat_map(|&i| points[3 * i..3 * i + 3].iter().copied())
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::synthetic::synthetic_examples;

    #[test]
    fn epochs_visit_every_example_once() {
        let config = PersonalTailorConfig::tiny();
        let set = TrainingSet {
            examples: synthetic_examples(&config, 10, 1),
            origins: Vec::new(),
            transplant_share: 0.0,
            scan_like: (0.0, ScanLikeParams::default()),
        };
        let mut seen: Vec<usize> = (0..5).flat_map(|s| set.batch_indices(9, s, 2)).collect();
        seen.sort();
        assert_eq!(seen, (0..10).collect::<Vec<_>>());
        assert_ne!(set.epoch_order(9, 0), set.epoch_order(9, 1));
        assert_eq!(set.batch_indices(9, 7, 3), set.batch_indices(9, 7, 3));
    }

    #[test]
    fn a_scan_like_draw_is_recentred_and_its_targets_move_with_it() {
        let config = PersonalTailorConfig::tiny();
        let example = synthetic_examples(&config, 1, 5).remove(0);
        let origins = PointOrigins {
            centre: [0.0; 3],
            slots: vec![0; example.points.len() / 3],
        };
        let upright = ScanLikeParams {
            one_sided_share: 1.0,
            ..ScanLikeParams::default().upright()
        };
        let set = TrainingSet {
            examples: vec![example.clone()],
            origins: vec![origins.clone()],
            transplant_share: 0.0,
            scan_like: (1.0, upright),
        };
        let mut rng = ChaCha8Rng::seed_from_u64(8);
        let drawn = set.scan_like_draw(example.clone(), Some(&origins), &mut rng);
        assert_eq!(drawn.points.len(), example.points.len());
        assert_ne!(drawn.points, example.points);
        let n = (drawn.points.len() / 3) as f32;
        for axis in 0..3 {
            let mean: f32 = drawn.points.iter().skip(axis).step_by(3).sum::<f32>() / n;
            assert!(mean.abs() < 1e-4, "centred on its own centroid: {mean}");
        }
        // Upright, every target moves by the same shift, the centroid's.
        let shift: Vec<f32> = (0..3)
            .map(|a| drawn.translations[a] - example.translations[a])
            .collect();
        assert!(
            shift.iter().any(|s| s.abs() > 1e-3),
            "one side seen moves the centroid"
        );
        for (k, (d, e)) in drawn
            .translations
            .iter()
            .zip(&example.translations)
            .enumerate()
        {
            assert!((d - e - shift[k % 3]).abs() < 1e-5);
        }
        assert_eq!(drawn.rotations.len(), example.rotations.len());
    }

    #[test]
    fn subsets_are_distinct_points_of_the_cloud() {
        let points: Vec<f32> = (0..300).map(|v| v as f32).collect();
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let subset = random_subset(&points, 40, &mut rng);
        assert_eq!(subset.len(), 120);
        let mut firsts: Vec<i64> = subset.chunks(3).map(|p| p[0] as i64).collect();
        assert!(firsts.iter().all(|v| v % 3 == 0));
        firsts.sort();
        firsts.dedup();
        assert_eq!(firsts.len(), 40);
    }
}
