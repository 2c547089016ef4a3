//! The training examples of a run held in memory, and the random batches drawn from them: each
//! epoch is a seeded permutation, each example gets a fresh random subset of its cloud and a
//! random prompt (see [`PromptMixing`]). Everything random derives from the run's seed and the
//! step, so a resumed run draws the same batches as an uninterrupted one.

use std::path::Path;

use burn::tensor::Device;
use rand_chacha::ChaCha8Rng;
use rand_chacha::rand_core::{RngCore, SeedableRng};

use crate::batch::{Batch, TrainingExample};
use crate::dataset::{LoadError, load_split};
use crate::network::PersonalTailorConfig;
use crate::prompt_mixing::PromptMixing;

/// Points kept per example in memory; each batch draws `config.points` of them.
pub const STORED_POINTS: usize = 4096;

/// The examples of one split, with their full clouds.
#[derive(Clone, Debug)]
pub struct TrainingSet {
    /// The examples, their clouds of [`STORED_POINTS`] points.
    pub examples: Vec<TrainingExample>,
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
        Ok(Self {
            examples: load_split(data_dir, name, &stored)?,
        })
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
                let mut random = || uniform(&mut rng);
                let mut example = mixing.apply(&self.examples[index], &mut random);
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
                example.points = crate::dataset::resample_points(&e.points, config.points);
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
/// spans almost the same box, so `Normalization::fit` at inference gives nearly that frame.
fn random_subset(points: &[f32], count: usize, rng: &mut ChaCha8Rng) -> Vec<f32> {
    let total = points.len() / 3;
    if total <= count {
        return crate::dataset::resample_points(points, count);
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
        };
        let mut seen: Vec<usize> = (0..5).flat_map(|s| set.batch_indices(9, s, 2)).collect();
        seen.sort();
        assert_eq!(seen, (0..10).collect::<Vec<_>>());
        assert_ne!(set.epoch_order(9, 0), set.epoch_order(9, 1));
        assert_eq!(set.batch_indices(9, 7, 3), set.batch_indices(9, 7, 3));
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
