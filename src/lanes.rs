//! Two f64 lanes in one SIMD register: SSE2 on x86-64 (part of every x86-64
//! CPU), simd128 on wasm32 when built with it (`.cargo/config.toml`), two
//! plain numbers elsewhere. Only multiply, add and subtract, each rounded as
//! the scalar operation (no fused multiply-add), so code written with
//! [`Lanes`] gives the bits of the same code on scalars.
//!
//! Why by hand: the hot loops of the flutter determinant (the LU's row
//! updates, the aerodynamic sums) run over rows of 2-24 numbers, and the
//! compiler's own vectorization of them pays a length and an aliasing test
//! per row and leaves the short rows scalar (measured: the LU of benchmark
//! (b) took as many instructions vectorized by the compiler as scalar).

/// m rounded up to even: the row stride of matrices worked on in pairs of
/// columns (the column past an odd m kept at zero).
pub fn padded(m: usize) -> usize {
    m + (m & 1)
}

/// Two f64 lanes.
#[derive(Clone, Copy)]
pub struct Lanes(imp::V);

impl Lanes {
    #[inline(always)]
    pub fn load(a: &[f64; 2]) -> Self {
        Lanes(imp::load(a))
    }
    #[inline(always)]
    pub fn store(self, a: &mut [f64; 2]) {
        imp::store(a, self.0)
    }
    #[inline(always)]
    pub fn splat(x: f64) -> Self {
        Lanes(imp::splat(x))
    }
}

impl core::ops::Mul for Lanes {
    type Output = Self;
    #[inline(always)]
    fn mul(self, o: Self) -> Self {
        Lanes(imp::mul(self.0, o.0))
    }
}

impl core::ops::Add for Lanes {
    type Output = Self;
    #[inline(always)]
    fn add(self, o: Self) -> Self {
        Lanes(imp::add(self.0, o.0))
    }
}

impl core::ops::Sub for Lanes {
    type Output = Self;
    #[inline(always)]
    fn sub(self, o: Self) -> Self {
        Lanes(imp::sub(self.0, o.0))
    }
}

#[cfg(all(target_arch = "x86_64", target_feature = "sse2"))]
mod imp {
    use core::arch::x86_64::*;
    pub type V = __m128d;
    // SAFETY (every block below): SSE2 is enabled for this build (the cfg
    // above), and the loads and stores go through a reference to two f64
    // (valid for 16 bytes; the unaligned forms need no alignment).
    #[inline(always)]
    pub fn load(a: &[f64; 2]) -> V {
        unsafe { _mm_loadu_pd(a.as_ptr()) }
    }
    #[inline(always)]
    pub fn store(a: &mut [f64; 2], v: V) {
        unsafe { _mm_storeu_pd(a.as_mut_ptr(), v) }
    }
    #[inline(always)]
    pub fn splat(x: f64) -> V {
        unsafe { _mm_set1_pd(x) }
    }
    #[inline(always)]
    pub fn mul(a: V, b: V) -> V {
        unsafe { _mm_mul_pd(a, b) }
    }
    #[inline(always)]
    pub fn add(a: V, b: V) -> V {
        unsafe { _mm_add_pd(a, b) }
    }
    #[inline(always)]
    pub fn sub(a: V, b: V) -> V {
        unsafe { _mm_sub_pd(a, b) }
    }
}

#[cfg(all(target_arch = "wasm32", target_feature = "simd128"))]
mod imp {
    use core::arch::wasm32::*;
    pub type V = v128;
    // SAFETY (loads and stores): through a reference to two f64, valid for
    // 16 bytes; wasm loads and stores need no alignment.
    #[inline(always)]
    pub fn load(a: &[f64; 2]) -> V {
        unsafe { v128_load(a.as_ptr() as *const v128) }
    }
    #[inline(always)]
    pub fn store(a: &mut [f64; 2], v: V) {
        unsafe { v128_store(a.as_mut_ptr() as *mut v128, v) }
    }
    #[inline(always)]
    pub fn splat(x: f64) -> V {
        f64x2_splat(x)
    }
    #[inline(always)]
    pub fn mul(a: V, b: V) -> V {
        f64x2_mul(a, b)
    }
    #[inline(always)]
    pub fn add(a: V, b: V) -> V {
        f64x2_add(a, b)
    }
    #[inline(always)]
    pub fn sub(a: V, b: V) -> V {
        f64x2_sub(a, b)
    }
}

#[cfg(not(any(
    all(target_arch = "x86_64", target_feature = "sse2"),
    all(target_arch = "wasm32", target_feature = "simd128")
)))]
mod imp {
    pub type V = [f64; 2];
    #[inline(always)]
    pub fn load(a: &[f64; 2]) -> V {
        *a
    }
    #[inline(always)]
    pub fn store(a: &mut [f64; 2], v: V) {
        *a = v
    }
    #[inline(always)]
    pub fn splat(x: f64) -> V {
        [x, x]
    }
    #[inline(always)]
    pub fn mul(a: V, b: V) -> V {
        [a[0] * b[0], a[1] * b[1]]
    }
    #[inline(always)]
    pub fn add(a: V, b: V) -> V {
        [a[0] + b[0], a[1] + b[1]]
    }
    #[inline(always)]
    pub fn sub(a: V, b: V) -> V {
        [a[0] - b[0], a[1] - b[1]]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lanes_round_as_scalars() {
        let (a, b) = ([0.1, -3.7e-5], [1.0 / 3.0, 2.9e7]);
        let mut out = [0.0; 2];
        let (x, y) = (Lanes::load(&a), Lanes::load(&b));
        (x * y - Lanes::splat(0.7) + x).store(&mut out);
        for j in 0..2 {
            assert_eq!(out[j], a[j] * b[j] - 0.7 + a[j]);
        }
    }
}
