//! A quick software rendering of a draped garment on its body: flat-shaded, z-buffered,
//! orthographic, one picture per view angle side by side.

use image::{Rgb, RgbImage};

use crate::cloth::Cloth;
use crate::mesh::TriMesh;
use crate::vec3::Vec3;

/// The body's colour.
const BODY: [f32; 3] = [0.78, 0.76, 0.74];
/// The background colour.
const BACKGROUND: Rgb<u8> = Rgb([255, 255, 255]);
/// Panel colours, cycled by panel index.
const PALETTE: [[f32; 3]; 10] = [
    [0.90, 0.35, 0.30],
    [0.25, 0.50, 0.85],
    [0.35, 0.70, 0.40],
    [0.95, 0.70, 0.20],
    [0.60, 0.40, 0.75],
    [0.20, 0.70, 0.75],
    [0.85, 0.45, 0.65],
    [0.55, 0.55, 0.30],
    [0.45, 0.30, 0.25],
    [0.30, 0.35, 0.55],
];

/// The colour of panel `label`.
pub fn panel_colour(label: u16) -> [f32; 3] {
    PALETTE[label as usize % PALETTE.len()]
}

/// Render the cloth on the body from each yaw angle (degrees; 0 looks at the front), each view
/// `size` pixels square, framed on the cloth.
pub fn render_views(body: &TriMesh, cloth: &Cloth, yaws: &[f32], size: u32) -> RgbImage {
    let mut img = RgbImage::from_pixel(size * yaws.len() as u32, size, BACKGROUND);
    let (lo, hi) = cloth.mesh.bounds();
    let centre = (lo + hi) * 0.5;
    let radius = ((hi - lo).length() * 0.5).max(1.0) * 1.05;
    for (k, &yaw) in yaws.iter().enumerate() {
        let view = View {
            yaw: yaw.to_radians(),
            pitch: 0.0,
            centre,
            scale: size as f32 / (2.0 * radius),
            size,
            left: k as u32 * size,
        };
        let mut depth = vec![f32::NEG_INFINITY; (size * size) as usize];
        view.draw(&mut img, &mut depth, body, |_| BODY);
        view.draw(&mut img, &mut depth, &cloth.mesh, |t| {
            panel_colour(cloth.labels[cloth.mesh.triangles[t][0] as usize])
        });
    }
    img
}

/// One orthographic view looking horizontally, turned `yaw` radians about y.
pub(crate) struct View {
    /// The view's turn about y (radians; 0 looks at the front, along -z).
    pub yaw: f32,
    /// How far (radians) the view looks down from the horizontal.
    pub pitch: f32,
    /// The world point at the picture's centre.
    pub centre: Vec3,
    /// Pixels per cm.
    pub scale: f32,
    /// The picture's width and height in pixels.
    pub size: u32,
    /// Where the picture starts in the image (pixels from the left).
    pub left: u32,
}

impl View {
    /// Screen x, screen y (down) and depth (towards the viewer) of a world point.
    pub fn project(&self, p: Vec3) -> Vec3 {
        let q = p - self.centre;
        let (s, c) = self.yaw.sin_cos();
        let (ps, pc) = self.pitch.sin_cos();
        let x = c * q.x - s * q.z;
        let z = s * q.x + c * q.z;
        let (y, z) = (pc * q.y - ps * z, ps * q.y + pc * z);
        let half = self.size as f32 / 2.0;
        Vec3::new(half + x * self.scale, half - y * self.scale, z)
    }

    /// The unit world direction towards the viewer.
    pub fn towards_viewer(&self) -> Vec3 {
        let (s, c) = self.yaw.sin_cos();
        let (ps, pc) = self.pitch.sin_cos();
        Vec3::new(s * pc, ps, c * pc)
    }

    fn draw(
        &self,
        img: &mut RgbImage,
        depth: &mut [f32],
        mesh: &TriMesh,
        colour: impl Fn(usize) -> [f32; 3],
    ) {
        let light = Vec3::new(0.3, 0.5, 0.8).normalized();
        for t in 0..mesh.triangles.len() {
            let [a, b, c] = mesh.corners(t).map(|p| self.project(p));
            let n = Vec3::new(b.x - a.x, -(b.y - a.y), b.z - a.z)
                .cross(Vec3::new(c.x - a.x, -(c.y - a.y), c.z - a.z))
                .normalized();
            let shade = 0.3 + 0.7 * n.dot(light).abs();
            let [r, g, bl] = colour(t).map(|v| (v * shade * 255.0).clamp(0.0, 255.0) as u8);
            self.fill(depth, [a, b, c], |x, y| {
                img.put_pixel(self.left + x, y, Rgb([r, g, bl]))
            });
        }
    }

    /// Rasterize a projected triangle into `depth`, calling `plot` for every pixel it wins.
    pub fn fill(&self, depth: &mut [f32], [a, b, c]: [Vec3; 3], mut plot: impl FnMut(u32, u32)) {
        let area = (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x);
        if area.abs() < 1e-9 {
            return;
        }
        let max = self.size as f32 - 1.0;
        let x0 = a.x.min(b.x).min(c.x).floor().clamp(0.0, max) as u32;
        let x1 = a.x.max(b.x).max(c.x).ceil().clamp(0.0, max) as u32;
        let y0 = a.y.min(b.y).min(c.y).floor().clamp(0.0, max) as u32;
        let y1 = a.y.max(b.y).max(c.y).ceil().clamp(0.0, max) as u32;
        for y in y0..=y1 {
            for x in x0..=x1 {
                let (px, py) = (x as f32 + 0.5, y as f32 + 0.5);
                let w0 = ((b.x - px) * (c.y - py) - (b.y - py) * (c.x - px)) / area;
                let w1 = ((c.x - px) * (a.y - py) - (c.y - py) * (a.x - px)) / area;
                let w2 = 1.0 - w0 - w1;
                if w0 < 0.0 || w1 < 0.0 || w2 < 0.0 {
                    continue;
                }
                let z = w0 * a.z + w1 * b.z + w2 * c.z;
                let i = (y * self.size + x) as usize;
                if z > depth[i] {
                    depth[i] = z;
                    plot(x, y);
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::solver::tests::sheet;

    #[test]
    fn front_view_shows_the_nearest_surface() {
        let mut cloth = sheet(4, 5.0, 0.0);
        for p in &mut cloth.mesh.positions {
            *p = Vec3::new(p.x, p.z, 5.0);
        }
        let body = TriMesh {
            positions: vec![
                Vec3::new(-50.0, -50.0, 0.0),
                Vec3::new(50.0, -50.0, 0.0),
                Vec3::new(0.0, 50.0, 0.0),
            ],
            triangles: vec![[0, 1, 2]],
        };
        let img = render_views(&body, &cloth, &[0.0, 180.0], 64);
        assert_eq!(img.dimensions(), (128, 64));
        let front = img.get_pixel(32, 32);
        let back = img.get_pixel(96, 32);
        assert!(
            front[0] > front[2],
            "front view sees the red sheet: {front:?}"
        );
        assert!(
            (back[0] as i32 - back[2] as i32).abs() < 20,
            "back view sees the grey body: {back:?}"
        );
    }
}
