//! Cross-modal association by optimal transport: a normalized MSE cost between prompt features
//! and local patch features, and a log-domain Sinkhorn with a fixed number of iterations, so
//! that the plan and the Wasserstein distance W_D stay differentiable.

use burn::config::Config;
use burn::tensor::Tensor;

/// Mass given to rows whose marginal is zero, so that their logarithm stays finite.
const MASS_FLOOR: f32 = 1e-9;

/// Configuration of the Sinkhorn solver.
#[derive(Config, Debug)]
pub struct SinkhornConfig {
    /// Entropic regularization, in units of the cost (which lies in `[0, 1]`).
    #[config(default = 0.05)]
    pub epsilon: f64,
    /// Row and column scaling rounds.
    #[config(default = 30)]
    pub iterations: usize,
}

/// A transport plan and what it costs.
#[derive(Clone, Debug)]
pub struct Association {
    /// The cost of moving a prompt's mass to a patch, `[B, S, g]`.
    pub cost: Tensor<3>,
    /// The transport plan, `[B, S, g]`; its rows sum to the prompt marginals, its columns to the
    /// patch marginals.
    pub plan: Tensor<3>,
    /// The Wasserstein distance W_D, the plan's total cost, `[B]`.
    pub distance: Tensor<1>,
}

/// The squared distance between unit-normalized features, divided by 4 so it lies in `[0, 1]`:
/// prompts `[B, S, D]` against patches `[B, g, D]` give `[B, S, g]`.
pub fn normalized_mse_cost(prompts: Tensor<3>, patches: Tensor<3>) -> Tensor<3> {
    let unit = |x: Tensor<3>| x.clone() / (x.powi_scalar(2).sum_dim(2) + 1e-12).sqrt();
    let (p, f) = (unit(prompts), unit(patches));
    let p2 = p.clone().powi_scalar(2).sum_dim(2);
    let f2 = f.clone().powi_scalar(2).sum_dim(2).swap_dims(1, 2);
    let cross = p.matmul(f.swap_dims(1, 2));
    ((p2 + f2 - cross * 2.0) / 4.0).clamp_min(0.0)
}

/// `log Σ exp` along `dim`, keeping the dimension, stabilized by the (constant) maximum.
fn log_sum_exp(x: Tensor<3>, dim: usize) -> Tensor<3> {
    let max = x.clone().max_dim(dim).detach();
    (x - max.clone()).exp().sum_dim(dim).log() + max
}

/// The entropic transport plan for `cost` `[B, S, g]` between row masses `[B, S]` and column
/// masses `[B, g]` (each summing to one per batch item; zero rows get no mass).
pub fn sinkhorn_plan(
    cost: Tensor<3>,
    row_mass: Tensor<2>,
    column_mass: Tensor<2>,
    config: &SinkhornConfig,
) -> Tensor<3> {
    let epsilon = config.epsilon as f32;
    let log_rows = row_mass.clamp_min(MASS_FLOOR).log().unsqueeze_dim::<3>(2);
    let log_columns = column_mass
        .clamp_min(MASS_FLOOR)
        .log()
        .unsqueeze_dim::<3>(1);
    let scaled = cost.neg() / epsilon;
    let mut f = log_rows.zeros_like();
    let mut g = log_columns.zeros_like();
    for _ in 0..config.iterations {
        f = log_rows.clone() - log_sum_exp(scaled.clone() + g.clone(), 2);
        g = log_columns.clone() - log_sum_exp(scaled.clone() + f.clone(), 1);
    }
    (scaled + f + g).exp()
}

/// The plan and W_D between prompt features `[B, S, D]` (mass spread evenly over the slots
/// with `active` `[B, S]` = 1) and patch features `[B, g, D]` (mass spread evenly).
pub fn associate(
    prompts: Tensor<3>,
    patches: Tensor<3>,
    active: Tensor<2>,
    config: &SinkhornConfig,
) -> Association {
    let [batch, patch_count, _] = patches.dims();
    let row_mass = active.clone() / active.sum_dim(1).clamp_min(1.0);
    let column_mass = Tensor::ones([batch, patch_count], &patches.device()) / patch_count as f32;
    let cost = normalized_mse_cost(prompts, patches);
    let plan = sinkhorn_plan(cost.clone(), row_mass, column_mass, config);
    let distance = (plan.clone() * cost.clone())
        .sum_dim(2)
        .sum_dim(1)
        .flatten(0, 2);
    Association {
        cost,
        plan,
        distance,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use burn::tensor::{Device, Distribution, TensorData};

    #[test]
    fn cost_is_zero_for_parallel_features_and_one_for_opposite() {
        let device = Device::flex();
        let prompts = Tensor::<3>::from_data(TensorData::new(vec![1.0, 0.0], [1, 1, 2]), &device);
        let patches = Tensor::<3>::from_data(
            TensorData::new(vec![3.0, 0.0, -1.0, 0.0], [1, 2, 2]),
            &device,
        );
        let cost = normalized_mse_cost(prompts, patches)
            .into_data()
            .try_to_vec::<f32>()
            .unwrap();
        assert!(cost[0].abs() < 1e-5 && (cost[1] - 1.0).abs() < 1e-5);
    }

    #[test]
    fn plan_has_the_requested_marginals() {
        let device = Device::flex();
        let prompts = Tensor::<3>::random([2, 5, 8], Distribution::Default, &device);
        let patches = Tensor::<3>::random([2, 7, 8], Distribution::Normal(0.0, 1.0), &device);
        let active = Tensor::<2>::from_data(
            TensorData::new(
                vec![1.0, 1.0, 0.0, 1.0, 0.0, 1.0, 1.0, 1.0, 1.0, 1.0],
                [2, 5],
            ),
            &device,
        );
        let config = SinkhornConfig::new().with_iterations(200);
        let association = associate(prompts, patches, active, &config);
        let rows = association
            .plan
            .clone()
            .sum_dim(2)
            .into_data()
            .try_to_vec::<f32>()
            .unwrap();
        let columns = association
            .plan
            .sum_dim(1)
            .into_data()
            .try_to_vec::<f32>()
            .unwrap();
        let expected_rows = [
            1.0 / 3.0,
            1.0 / 3.0,
            0.0,
            1.0 / 3.0,
            0.0,
            0.2,
            0.2,
            0.2,
            0.2,
            0.2,
        ];
        for (row, expected) in rows.iter().zip(expected_rows) {
            assert!(
                (row - expected).abs() < 1e-3,
                "row mass {row}, expected {expected}"
            );
        }
        for column in columns {
            assert!((column - 1.0 / 7.0).abs() < 1e-4, "column mass {column}");
        }
        let distance = association
            .distance
            .into_data()
            .try_to_vec::<f32>()
            .unwrap();
        assert!(distance.iter().all(|d| (0.0..=1.0).contains(d)));
    }

    #[test]
    fn plan_moves_mass_to_the_cheapest_patch() {
        let device = Device::flex();
        let prompts = Tensor::<3>::from_data(
            TensorData::new(vec![1.0, 0.0, 0.0, 1.0], [1, 2, 2]),
            &device,
        );
        let patches = Tensor::<3>::from_data(
            TensorData::new(vec![0.0, 1.0, 1.0, 0.0], [1, 2, 2]),
            &device,
        );
        let active = Tensor::<2>::ones([1, 2], &device);
        let association = associate(prompts, patches, active, &SinkhornConfig::new());
        let plan = association.plan.into_data().try_to_vec::<f32>().unwrap();
        assert!(plan[1] > 0.49 && plan[2] > 0.49, "plan {plan:?}");
        assert!(association.distance.into_scalar::<f32>() < 1e-3);
    }
}
