//! Faces of an unstructured mesh: interior faces with the orientation of
//! their second side, tagged boundary faces, the link of every element face,
//! and the corner sets and orientation matching the connectivity uses.

/// How the reference coordinates of one side of a face map onto the other's.
///
/// Tangential axis `a` of the first side runs along tangential axis
/// `axis[a]` of the second side, reversed where `flip[a]`. Only the first
/// $D - 1$ entries are used.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Default)]
pub struct FaceOrientation {
    /// Matching tangential axis on the second side.
    pub axis: [u8; 2],
    /// Whether that axis runs the other way.
    pub flip: [bool; 2],
}

impl FaceOrientation {
    /// Both sides parametrised alike.
    pub const IDENTITY: Self = Self { axis: [0, 1], flip: [false, false] };

    /// Index on the second side of face node `k` of the first side, with `n`
    /// nodes per direction and `dt = D - 1` tangential directions.
    #[inline]
    pub fn map_node(&self, k: usize, n: usize, dt: usize) -> usize {
        match dt {
            0 => 0,
            1 => {
                if self.flip[0] {
                    n - 1 - k
                } else {
                    k
                }
            }
            _ => {
                let i = [k % n, k / n];
                let mut r = [0usize; 2];
                for a in 0..2 {
                    r[self.axis[a] as usize] = if self.flip[a] { n - 1 - i[a] } else { i[a] };
                }
                r[0] + n * r[1]
            }
        }
    }
}

/// A face between two elements (or an element and itself across a periodic
/// boundary).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct InteriorFace {
    /// The two elements; the normal points out of `elements[0]`.
    pub elements: [usize; 2],
    /// Their local face numbers.
    pub local: [usize; 2],
    /// Orientation of side 1 relative to side 0.
    pub orientation: FaceOrientation,
}

/// A face on the domain boundary.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BoundaryFace {
    /// The element.
    pub element: usize,
    /// Its local face number.
    pub local: usize,
    /// Index into [`UnstructuredMesh::boundary_tags`](super::UnstructuredMesh::boundary_tags).
    pub tag: usize,
}

/// What lies behind one local face of an element.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FaceLink {
    /// Interior face `face`, this element being side `side` (0 or 1).
    Interior {
        /// Index into [`UnstructuredMesh::interior_faces`](super::UnstructuredMesh::interior_faces).
        face: usize,
        /// Which side of it.
        side: usize,
    },
    /// Boundary face `index`.
    Boundary {
        /// Index into [`UnstructuredMesh::boundary_faces`](super::UnstructuredMesh::boundary_faces).
        index: usize,
    },
}

/// Element corners of local face `f` in tangential tensor order.
pub(crate) fn face_corners<const D: usize>(f: usize) -> Vec<usize> {
    let (d, s) = (f / 2, f % 2);
    let tangential: Vec<usize> = (0..D).filter(|&k| k != d).collect();
    (0..1usize << (D - 1))
        .map(|c| {
            let mut corner = s << d;
            for (a, &t) in tangential.iter().enumerate() {
                corner |= ((c >> a) & 1) << t;
            }
            corner
        })
        .collect()
}

/// The orientation that maps the face with corner ids `a` onto the face with
/// corner ids `b` (both in tangential tensor order), if they match.
pub(super) fn orientation_between(a: &[usize], b: &[usize], dt: usize) -> Option<FaceOrientation> {
    let pos = |v: usize| b.iter().position(|&w| w == v);
    let p0 = pos(a[0])?;
    let mut o = FaceOrientation::default();
    for ax in 0..dt {
        let pa = pos(a[1 << ax])?;
        let diff = p0 ^ pa;
        if diff.count_ones() != 1 {
            return None;
        }
        let bax = diff.trailing_zeros() as usize;
        o.axis[ax] = bax as u8;
        o.flip[ax] = (p0 >> bax) & 1 == 1;
    }
    // Every corner must map where the orientation says.
    for (c, &v) in a.iter().enumerate() {
        let mut r = 0;
        for ax in 0..dt {
            let bit = (c >> ax) & 1;
            let bit = if o.flip[ax] { 1 - bit } else { bit };
            r |= bit << o.axis[ax];
        }
        if b[r] != v {
            return None;
        }
    }
    Some(o)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orientation_of_a_rotated_face() {
        // Face corners a (tensor order) and the same face seen rotated by 90°.
        let a = [10, 11, 12, 13];
        let b = [11, 13, 10, 12];
        let o = orientation_between(&a, &b, 2).unwrap();
        for (c, &v) in a.iter().enumerate() {
            // corner c of a is node (i0, i1) in {0, n-1}^2 with n = 2
            assert_eq!(b[o.map_node(c, 2, 2)], v);
        }
        assert!(orientation_between(&a, &[10, 12, 13, 11], 2).is_none());
    }
}
