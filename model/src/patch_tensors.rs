//! A batch of patch indices uploaded to the device, ready for `select` gathers.

use burn::tensor::{Device, Int, Tensor, TensorData};

use crate::patches::PatchIndices;

/// The patch indices of a batch of clouds as device tensors, flattened over the batch so that
/// one `select` on the `[B * N, 3]` points gathers every patch.
#[derive(Clone, Debug)]
pub struct PatchTensors {
    /// Index into the flattened `[B * N]` points of each patch centre, `[B * g]`.
    pub centres: Tensor<1, Int>,
    /// Index into the flattened `[B * N]` points of each patch point, `[B * g * k]`.
    pub neighbours: Tensor<1, Int>,
    /// Clouds in the batch (B).
    pub batch_size: usize,
    /// Patches per cloud (g).
    pub patch_count: usize,
    /// Points per patch (k).
    pub patch_size: usize,
}

impl PatchTensors {
    /// Uploads the patches of `batch`, whose clouds hold `points_per_cloud` points each; every
    /// cloud must have the same patch count and size.
    pub fn new(batch: &[PatchIndices], points_per_cloud: usize, device: &Device) -> Self {
        let patch_count = batch.first().map_or(0, |p| p.centres.len());
        let patch_size = batch.first().map_or(0, |p| p.patch_size);
        let offset = |cloud: usize, index: usize| (cloud * points_per_cloud + index) as i64;
        let mut centres = Vec::with_capacity(batch.len() * patch_count);
        let mut neighbours = Vec::with_capacity(batch.len() * patch_count * patch_size);
        for (cloud, patches) in batch.iter().enumerate() {
            assert_eq!(patches.centres.len(), patch_count, "patch counts differ");
            assert_eq!(patches.patch_size, patch_size, "patch sizes differ");
            centres.extend(patches.centres.iter().map(|&i| offset(cloud, i)));
            neighbours.extend(patches.neighbours.iter().map(|&i| offset(cloud, i)));
        }
        let centre_count = centres.len();
        let neighbour_count = neighbours.len();
        Self {
            centres: Tensor::from_data(TensorData::new(centres, [centre_count]), device),
            neighbours: Tensor::from_data(TensorData::new(neighbours, [neighbour_count]), device),
            batch_size: batch.len(),
            patch_count,
            patch_size,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn indices_are_offset_by_cloud() {
        let device = Device::flex();
        let patches = PatchIndices {
            centres: vec![1],
            neighbours: vec![1, 0],
            patch_size: 2,
        };
        let tensors = PatchTensors::new(&[patches.clone(), patches], 3, &device);
        let centres = tensors
            .centres
            .into_data()
            .convert::<i64>()
            .try_to_vec::<i64>();
        let neighbours = tensors
            .neighbours
            .into_data()
            .convert::<i64>()
            .try_to_vec::<i64>();
        assert_eq!(centres.unwrap(), vec![1, 4]);
        assert_eq!(neighbours.unwrap(), vec![1, 0, 4, 3]);
        assert_eq!((tensors.batch_size, tensors.patch_count), (2, 1));
    }
}
