//! Face traces and surface lifting on Gauss–Legendre nodes.
//!
//! A Gauss–Legendre element has no nodes on its faces. The state on face
//! $(d, s)$ at face node $k$ is the interpolant along the line of nodes
//! through $k$ normal to the face,
//! $$\mathbf u^{(d,s)}_k = \sum_{j=0}^{N} \ell_j(\pm 1)\,\mathbf u_{k + j\,\sigma_d},$$
//! ($\sigma_d$ the tensor stride of direction $d$), and the outward flux
//! $\mathbf G_k$ there is lifted onto the same line with
//! $\ell_j(\pm 1)/w_j$ (Kopriva 2009, §5.4; FLEXI's `ProlongToFace` and
//! `SurfIntCons`). On Gauss–Lobatto nodes both reduce to the face node
//! itself (and the operators take that path directly).

use super::DgSpace;
use super::kernel::LineLength;

/// The traces of element `e` (states `ue`) on its $2D$ faces into `out`
/// (face-major, element ordering of the face nodes, `2D * fl` entries).
#[inline(always)]
pub(crate) fn element_traces<const D: usize, const NV: usize, N: LineLength>(
    space: &DgSpace<D>,
    n: N,
    ue: &[[f64; NV]],
    out: &mut [[f64; NV]],
) {
    let n = n.get();
    let fl = n.pow(D as u32 - 1);
    for f in 0..2 * D {
        let (d, s) = (f / 2, f % 2);
        let stride = space.tensor.stride(d);
        let l = &space.ops.face_interpolation[s][..n];
        let first = &space.local_face_nodes[2 * d * fl..(2 * d + 1) * fl];
        for (k, o) in out[f * fl..(f + 1) * fl].iter_mut().enumerate() {
            let base = first[k] as usize;
            let mut acc = [0.0; NV];
            for (j, w) in l.iter().enumerate() {
                let u = &ue[base + j * stride];
                for c in 0..NV {
                    acc[c] += w * u[c];
                }
            }
            *o = acc;
        }
    }
}

/// Adds the lifting of face fluxes onto the nodes of element `e`:
/// `flux(f, k)` is the stored flux of face `f` at face node `k` (element
/// ordering) times its sign seen from outside, lifted with
/// $\ell_j(\pm 1)/w_j$ along the line through `k`.
#[inline(always)]
pub(crate) fn lift_faces<const D: usize, const NV: usize, N: LineLength>(
    space: &DgSpace<D>,
    n: N,
    e: usize,
    face_flux: &[[f64; NV]],
    out: &mut [[f64; NV]],
) {
    let n = n.get();
    let fl = n.pow(D as u32 - 1);
    for f in 0..2 * D {
        let (d, s) = (f / 2, f % 2);
        let slot = e * 2 * D + f;
        let sign = space.gather_sign[slot];
        let stride = space.tensor.stride(d);
        let lift = &space.ops.face_lift[s][..n];
        let first = &space.local_face_nodes[2 * d * fl..(2 * d + 1) * fl];
        for k in 0..fl {
            let g = &face_flux[space.gather[slot * fl + k] as usize];
            let base = first[k] as usize;
            for (j, w) in lift.iter().enumerate() {
                let w = sign * w;
                let o = &mut out[base + j * stride];
                for c in 0..NV {
                    o[c] += w * g[c];
                }
            }
        }
    }
}

impl<const D: usize> DgSpace<D> {
    /// Values at the nodes of the space, `components` per node (flat,
    /// node-major), re-interpolated per element onto the $N + 1$
    /// Gauss–Lobatto points per direction, which contain the element's
    /// faces and corners: how output and point location see a
    /// Gauss–Legendre element whole (exact for the polynomial the nodes
    /// represent, so for the coordinates of every multilinear element).
    /// On a space whose faces carry nodes the values are returned as given.
    pub(crate) fn on_closed_points(&self, values: &[f64], components: usize) -> Vec<f64> {
        if !self.traced {
            return values.to_vec();
        }
        let nn = self.tensor.len();
        let closed = crate::quadrature::gauss_lobatto(self.ops.n()).map(|r| r.nodes).unwrap_or_default();
        let m = self.ops.basis.interpolation_matrix(&closed);
        let mut out = values.to_vec();
        for element in out.chunks_mut(nn * components) {
            self.tensor.apply_along_lines(&m, element, components);
        }
        out
    }

    /// The node coordinates on the closed points of [`Self::on_closed_points`].
    pub(crate) fn closed_point_coordinates(&self) -> Vec<[f64; D]> {
        let flat: Vec<f64> = self.geometry.x.iter().flatten().copied().collect();
        self.on_closed_points(&flat, D).chunks(D).map(|p| std::array::from_fn(|c| p[c])).collect()
    }
}
