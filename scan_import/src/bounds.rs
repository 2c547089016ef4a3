//! The axis-aligned box around a set of points.

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// The smallest coordinate on each axis.
    pub min: [f32; 3],
    /// The largest coordinate on each axis.
    pub max: [f32; 3],
}

impl Bounds {
    /// The box around `points`, or `None` when there are none.
    pub fn of(points: &[[f32; 3]]) -> Option<Bounds> {
        let first = *points.first()?;
        let mut b = Bounds {
            min: first,
            max: first,
        };
        for p in points {
            for ((lo, hi), &c) in b.min.iter_mut().zip(&mut b.max).zip(p) {
                *lo = lo.min(c);
                *hi = hi.max(c);
            }
        }
        Some(b)
    }

    /// The box's side lengths along x, y and z.
    pub fn size(&self) -> [f32; 3] {
        [0, 1, 2].map(|a| self.max[a] - self.min[a])
    }

    /// The length of the box's longest side.
    pub fn longest_side(&self) -> f32 {
        let s = self.size();
        s[0].max(s[1]).max(s[2])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn box_spans_the_points() {
        let b = Bounds::of(&[[0.0, 1.0, 2.0], [3.0, -1.0, 2.5]]).unwrap();
        assert_eq!(b.min, [0.0, -1.0, 2.0]);
        assert_eq!(b.size(), [3.0, 2.0, 0.5]);
        assert_eq!(b.longest_side(), 3.0);
        assert_eq!(Bounds::of(&[]), None);
    }
}
