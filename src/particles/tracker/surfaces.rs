//! Tagged boundary surfaces that particles hit: segments in 2-D, planes and
//! planar polygons in 3-D.
//!
//! A surface has a unit normal $\mathbf n$ pointing into the fluid and two
//! in-surface axes $\mathbf e_1, \mathbf e_2$ (in 2-D $\mathbf e_2 = 0$). A wall
//! event is the signed distance $g = \mathbf n\cdot(\mathbf x - \mathbf x_0)$,
//! counted when it crosses zero from either side (a wall is solid both ways;
//! the normal fixes only the sign conventions of the impact record) and
//! accepted only where the crossing point lies on the surface
//! ([`Surface::covers`]). Impact positions are the coordinates
//! $(\mathbf e_1\cdot(\mathbf x - \mathbf x_0),\ \mathbf e_2\cdot(\mathbf x - \mathbf x_0))$.

use serde::{Deserialize, Serialize};

/// A tagged boundary surface in `D` dimensions.
pub trait Surface<const D: usize>: Send + Sync {
    /// Tag (for statistics and reports).
    fn tag(&self) -> &str;
    /// Reference point $\mathbf x_0$ (origin of the surface coordinates).
    fn origin(&self) -> [f64; D];
    /// Unit normal into the fluid.
    fn normal(&self) -> [f64; D];
    /// In-surface unit axes $\mathbf e_1, \mathbf e_2$ ($\mathbf e_2 = 0$ in 2-D).
    fn axes(&self) -> [[f64; D]; 2];
    /// Whether the projection of `x` onto the surface's plane lies on the surface.
    fn covers(&self, x: &[f64]) -> bool;
    /// Extent along $\mathbf e_1$ from the origin (m), the range of impact histograms.
    fn extent(&self) -> f64;
    /// Signed distance of `x` to the surface's line or plane (positive on the fluid side).
    fn signed_distance(&self, x: &[f64]) -> f64 {
        dot(&self.normal(), &sub(x, &self.origin()))
    }
    /// Surface coordinates of the projection of `x`.
    fn coordinates(&self, x: &[f64]) -> [f64; 2] {
        let r = sub(x, &self.origin());
        let [e1, e2] = self.axes();
        [dot(&e1, &r), dot(&e2, &r)]
    }
}

fn dot<const D: usize>(a: &[f64; D], b: &[f64; D]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

fn sub<const D: usize>(x: &[f64], o: &[f64; D]) -> [f64; D] {
    std::array::from_fn(|k| x[k] - o[k])
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
}

fn normalised(a: [f64; 3]) -> Option<[f64; 3]> {
    let l = dot(&a, &a).sqrt();
    (l > 0.0 && l.is_finite()).then(|| a.map(|x| x / l))
}

/// A tagged wall segment from `a` to `b` (m), fluid on the left
/// (normal = tangent rotated by +90°).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Wall {
    /// Start point (m).
    pub a: [f64; 2],
    /// End point (m).
    pub b: [f64; 2],
    /// Tag.
    pub tag: String,
}

impl Wall {
    /// Length (m).
    pub fn length(&self) -> f64 {
        ((self.b[0] - self.a[0]).powi(2) + (self.b[1] - self.a[1]).powi(2)).sqrt()
    }
    /// Unit tangent from `a` to `b`.
    pub fn tangent(&self) -> [f64; 2] {
        let l = self.length();
        [(self.b[0] - self.a[0]) / l, (self.b[1] - self.a[1]) / l]
    }
    /// Position of the projection of `x` along the wall from `a` (m).
    pub fn position(&self, x: &[f64]) -> f64 {
        self.coordinates(x)[0]
    }
}

impl Surface<2> for Wall {
    fn tag(&self) -> &str {
        &self.tag
    }
    fn origin(&self) -> [f64; 2] {
        self.a
    }
    fn normal(&self) -> [f64; 2] {
        let t = self.tangent();
        [-t[1], t[0]]
    }
    fn axes(&self) -> [[f64; 2]; 2] {
        [self.tangent(), [0.0; 2]]
    }
    fn covers(&self, x: &[f64]) -> bool {
        (0.0..=self.length()).contains(&self.position(x))
    }
    fn extent(&self) -> f64 {
        self.length()
    }
}

/// An infinite plane through `point` with unit normal into the fluid; $\mathbf e_1$
/// is the normalised component of `axis` normal to the plane.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Plane {
    point: [f64; 3],
    normal: [f64; 3],
    e1: [f64; 3],
    extent: f64,
    tag: String,
}

impl Plane {
    /// The plane through `point` with fluid-side normal `normal`; `axis` fixes
    /// $\mathbf e_1$ and `extent` (m) the histogram range along it. `None` if the
    /// normal is zero, `axis` is parallel to it, `point` is not finite or
    /// `extent` is not positive and finite.
    pub fn new(point: [f64; 3], normal: [f64; 3], axis: [f64; 3], extent: f64, tag: &str) -> Option<Self> {
        if !(extent > 0.0 && extent.is_finite() && point.iter().all(|c| c.is_finite())) {
            return None;
        }
        let normal = normalised(normal)?;
        let a = dot(&axis, &normal);
        let e1 = normalised(std::array::from_fn(|k| axis[k] - a * normal[k]))?;
        Some(Self { point, normal, e1, extent, tag: tag.into() })
    }
}

impl Surface<3> for Plane {
    fn tag(&self) -> &str {
        &self.tag
    }
    fn origin(&self) -> [f64; 3] {
        self.point
    }
    fn normal(&self) -> [f64; 3] {
        self.normal
    }
    fn axes(&self) -> [[f64; 3]; 2] {
        [self.e1, cross(self.normal, self.e1)]
    }
    fn covers(&self, _x: &[f64]) -> bool {
        true
    }
    fn extent(&self) -> f64 {
        self.extent
    }
}

/// A planar polygon (convex or not) with vertices in order; the fluid lies on
/// the side from which the vertices run counter-clockwise (right-hand rule).
/// $\mathbf e_1$ runs along the first edge, the origin is the first vertex.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Polygon {
    vertices: Vec<[f64; 3]>,
    local: Vec<[f64; 2]>,
    normal: [f64; 3],
    e1: [f64; 3],
    tag: String,
}

/// Why a polygon was rejected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum PolygonError {
    /// Fewer than three vertices.
    #[error("polygon '{tag}' has {n} vertices; at least 3 are needed")]
    TooFewVertices {
        /// Tag.
        tag: String,
        /// Vertex count.
        n: usize,
    },
    /// Zero area or a zero-length first edge.
    #[error("polygon '{tag}' is degenerate (zero area or zero-length first edge)")]
    Degenerate {
        /// Tag.
        tag: String,
    },
    /// A vertex off the plane by more than 1e-9 of the polygon's size.
    #[error("polygon '{tag}': vertex {vertex} lies {distance:e} m off the plane")]
    NotPlanar {
        /// Tag.
        tag: String,
        /// Vertex index.
        vertex: usize,
        /// Distance (m).
        distance: f64,
    },
}

impl Polygon {
    /// The polygon with these vertices (m); the normal comes from Newell's method.
    pub fn new(vertices: Vec<[f64; 3]>, tag: &str) -> Result<Self, PolygonError> {
        let n = vertices.len();
        if n < 3 {
            return Err(PolygonError::TooFewVertices { tag: tag.into(), n });
        }
        let mut newell = [0.0; 3];
        for i in 0..n {
            let (p, q) = (vertices[i], vertices[(i + 1) % n]);
            newell[0] += (p[1] - q[1]) * (p[2] + q[2]);
            newell[1] += (p[2] - q[2]) * (p[0] + q[0]);
            newell[2] += (p[0] - q[0]) * (p[1] + q[1]);
        }
        let degenerate = || PolygonError::Degenerate { tag: tag.into() };
        let normal = normalised(newell).ok_or_else(degenerate)?;
        let v0 = vertices[0];
        let edge = sub(&vertices[1], &v0);
        let e1 =
            normalised(std::array::from_fn(|k| edge[k] - dot(&edge, &normal) * normal[k])).ok_or_else(degenerate)?;
        let e2 = cross(normal, e1);
        let size = vertices.iter().map(|v| dot(&sub(v, &v0), &sub(v, &v0)).sqrt()).fold(0.0, f64::max);
        let mut local = Vec::with_capacity(n);
        for (i, v) in vertices.iter().enumerate() {
            let r = sub(v, &v0);
            let distance = dot(&normal, &r).abs();
            if distance > 1e-9 * size {
                return Err(PolygonError::NotPlanar { tag: tag.into(), vertex: i, distance });
            }
            local.push([dot(&e1, &r), dot(&e2, &r)]);
        }
        Ok(Self { vertices, local, normal, e1, tag: tag.into() })
    }

    /// The vertices (m).
    pub fn vertices(&self) -> &[[f64; 3]] {
        &self.vertices
    }
}

impl Surface<3> for Polygon {
    fn tag(&self) -> &str {
        &self.tag
    }
    fn origin(&self) -> [f64; 3] {
        self.vertices[0]
    }
    fn normal(&self) -> [f64; 3] {
        self.normal
    }
    fn axes(&self) -> [[f64; 3]; 2] {
        [self.e1, cross(self.normal, self.e1)]
    }
    /// Crossing-number test in the polygon's plane (points on an edge count
    /// for one of the two polygons sharing it).
    fn covers(&self, x: &[f64]) -> bool {
        let [px, py] = self.coordinates(x);
        let n = self.local.len();
        let mut inside = false;
        for i in 0..n {
            let (a, b) = (self.local[i], self.local[(i + 1) % n]);
            if (a[1] > py) != (b[1] > py) {
                let xc = a[0] + (py - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if px < xc {
                    inside = !inside;
                }
            }
        }
        inside
    }
    fn extent(&self) -> f64 {
        self.local.iter().map(|p| p[0]).fold(0.0, f64::max)
    }
}

/// A 3-D surface: a plane or a polygon (so one run can mix both).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Surface3d {
    /// An infinite plane.
    Plane(Plane),
    /// A planar polygon.
    Polygon(Polygon),
}

macro_rules! forward {
    ($s:expr, $f:ident $(, $a:expr)*) => {
        match $s {
            Surface3d::Plane(p) => p.$f($($a),*),
            Surface3d::Polygon(p) => p.$f($($a),*),
        }
    };
}

impl Surface<3> for Surface3d {
    fn tag(&self) -> &str {
        forward!(self, tag)
    }
    fn origin(&self) -> [f64; 3] {
        forward!(self, origin)
    }
    fn normal(&self) -> [f64; 3] {
        forward!(self, normal)
    }
    fn axes(&self) -> [[f64; 3]; 2] {
        forward!(self, axes)
    }
    fn covers(&self, x: &[f64]) -> bool {
        forward!(self, covers, x)
    }
    fn extent(&self) -> f64 {
        forward!(self, extent)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn polygon_geometry() {
        // Unit square in z = 1, counter-clockwise seen from +z: normal +z.
        let sq = Polygon::new(vec![[0., 0., 1.], [1., 0., 1.], [1., 1., 1.], [0., 1., 1.]], "sq").unwrap();
        assert_eq!(sq.normal(), [0.0, 0.0, 1.0]);
        assert!((sq.signed_distance(&[0.3, 0.3, 1.5]) - 0.5).abs() < 1e-15);
        assert!(sq.covers(&[0.5, 0.5, 3.0]) && !sq.covers(&[1.5, 0.5, 1.0]) && !sq.covers(&[0.5, -0.1, 1.0]));
        assert_eq!(sq.coordinates(&[0.25, 0.75, 7.0]), [0.25, 0.75]);
        assert_eq!(sq.extent(), 1.0);
        // Non-convex L shape: the notch is not covered.
        let l =
            Polygon::new(vec![[0., 0., 0.], [2., 0., 0.], [2., 1., 0.], [1., 1., 0.], [1., 2., 0.], [0., 2., 0.]], "L")
                .unwrap();
        assert!(l.covers(&[0.5, 1.5, 0.0]) && l.covers(&[1.5, 0.5, 0.0]) && !l.covers(&[1.5, 1.5, 0.0]));
    }

    #[test]
    fn polygon_errors_name_the_polygon() {
        let e = Polygon::new(vec![[0.; 3], [1., 0., 0.]], "two").unwrap_err();
        assert!(e.to_string().contains("'two'"));
        let e = Polygon::new(vec![[0.; 3], [1., 0., 0.], [2., 0., 0.]], "line").unwrap_err();
        assert_eq!(e, PolygonError::Degenerate { tag: "line".into() });
        let e = Polygon::new(vec![[0., 0., 0.], [1., 0., 0.], [1., 1., 0.1], [0., 1., 0.]], "warped").unwrap_err();
        assert!(matches!(e, PolygonError::NotPlanar { .. }));
    }

    #[test]
    fn plane_and_wall_axes() {
        let p = Plane::new([0., 0., 2.], [0., 0., -3.], [1., 0., 1.], 0.01, "sub").unwrap();
        assert_eq!(p.normal(), [0.0, 0.0, -1.0]);
        assert_eq!(p.axes()[0], [1.0, 0.0, 0.0]);
        assert!(Plane::new([0.; 3], [0., 0., 1.], [0., 0., 2.], 1.0, "bad").is_none());
        let w = Wall { a: [0.0, 0.0], b: [0.0, 2.0], tag: "w".into() };
        assert_eq!(w.normal(), [-1.0, 0.0]);
        assert!(w.covers(&[-0.5, 1.0]) && !w.covers(&[-0.5, 2.5]));
    }
}
