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

/// A kernel call that [`vectorised`] may compile for wider registers: one
/// element's or one face's work. Implementations mark [`VectorJob::run`]
/// `#[inline(always)]`, and everything hot below it is `#[inline(always)]`
/// too, so the whole body is compiled inside the target-feature function
/// (a closure could not be forced inline there, and one that is not runs
/// as built).
pub(crate) trait VectorJob {
    /// What the job returns.
    type Output;
    /// Runs the job.
    fn run(self) -> Self::Output;
}

/// Runs `job` compiled for AVX2 and FMA (x86-64-v3) when the processor has
/// them, else as the crate was built (x86-64 builds default to SSE2).
///
/// The element, face and trace passes call their per-element and per-face
/// kernels through this, so a library built for any x86-64 uses the wider
/// registers where they exist. The results are bitwise the same on both
/// paths: Rust never contracts `a * b + c` into a fused multiply–add, so
/// enabling FMA only changes how explicit `mul_add` calls are executed
/// (correctly rounded either way), and vectorisation does not reorder
/// floating-point operations. The detection is a cached flag test.
#[inline(always)]
pub(crate) fn vectorised<J: VectorJob>(job: J) -> J::Output {
    #[cfg(target_arch = "x86_64")]
    if wide_registers() {
        #[target_feature(enable = "avx2,fma")]
        fn v3<J: VectorJob>(job: J) -> J::Output {
            job.run()
        }
        // SAFETY: `v3` only requires AVX2 and FMA, which `wide_registers` detected.
        #[allow(unsafe_code)]
        return unsafe { v3(job) };
    }
    job.run()
}

/// Whether [`vectorised`] takes its AVX2 and FMA path (x86-64 processors that
/// have both, unless [`set_wide_registers`] turned it off).
#[inline(always)]
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
pub(crate) fn wide_registers() -> bool {
    #[cfg(target_arch = "x86_64")]
    {
        !NARROW.load(std::sync::atomic::Ordering::Relaxed)
            && std::arch::is_x86_feature_detected!("avx2")
            && std::arch::is_x86_feature_detected!("fma")
    }
    #[cfg(not(target_arch = "x86_64"))]
    false
}

/// Set to keep [`vectorised`] on the as-built path (the bitwise test).
#[cfg_attr(not(target_arch = "x86_64"), allow(dead_code))]
static NARROW: std::sync::atomic::AtomicBool = std::sync::atomic::AtomicBool::new(false);

/// Lets [`vectorised`] use AVX2 and FMA where the processor has them
/// (`true`, the default) or not; for the test that both paths agree bitwise.
#[cfg(test)]
pub(crate) fn set_wide_registers(on: bool) {
    NARROW.store(!on, std::sync::atomic::Ordering::Relaxed);
}
