//! Kernel plumbing: the number of nodes per direction as a type.
//!
//! Element kernels take the line length $N + 1$ as a [`LineLength`]. The
//! operators pass [`Fixed`] for degrees 1–5, so every line loop has a
//! compile-time trip count and unrolls, and [`Dynamic`] for the other
//! degrees. [`dispatch`] picks between them once per right-hand side.

/// The number of nodes per direction, $N + 1$.
pub trait LineLength: Copy + Send + Sync {
    /// The value.
    fn get(self) -> usize;
}

/// $N + 1$ known at compile time.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Fixed<const N: usize>;

impl<const N: usize> LineLength for Fixed<N> {
    #[inline(always)]
    fn get(self) -> usize {
        N
    }
}

/// $N + 1$ known at run time.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Dynamic(pub usize);

impl LineLength for Dynamic {
    #[inline(always)]
    fn get(self) -> usize {
        self.0
    }
}

/// A computation generic over the line length, run by [`dispatch`].
pub trait KernelJob {
    /// What the job returns.
    type Output;
    /// Runs the job with `n` nodes per direction.
    fn run<N: LineLength>(self, n: N) -> Self::Output;
}

/// Runs `job` with [`Fixed`] line lengths 2–6 (degrees 1–5) and [`Dynamic`]
/// otherwise.
#[inline]
pub fn dispatch<J: KernelJob>(n: usize, job: J) -> J::Output {
    match n {
        2 => job.run(Fixed::<2>),
        3 => job.run(Fixed::<3>),
        4 => job.run(Fixed::<4>),
        5 => job.run(Fixed::<5>),
        6 => job.run(Fixed::<6>),
        n => job.run(Dynamic(n)),
    }
}

/// Calls `f(d, start, stride)` for every line of an element with `n` nodes
/// per direction in `D` directions (tensor ordering): the line along
/// direction `d` through the nodes `start + k * stride`, `k = 0..n`.
#[inline(always)]
pub(crate) fn for_each_line<const D: usize>(n: usize, mut f: impl FnMut(usize, usize, usize)) {
    let nn = n.pow(D as u32);
    let mut stride = 1;
    for d in 0..D {
        for outer in 0..nn / (stride * n) {
            for inner in 0..stride {
                f(d, outer * stride * n + inner, stride);
            }
        }
        stride *= n;
    }
}
