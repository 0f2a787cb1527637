//! Small dense linear algebra on the stack: Cholesky solves of the `M×M` normal matrices
//! `Â_F Â_Fᵀ`, Euclidean norms and per-row tolerance tests.

/// Smallest accepted Cholesky pivot of the (unit-scaled) generalised Hessian.
const PIVOT_MIN: f64 = 1e-11;

/// Cholesky solve of the SPD `M×M` system (lower triangle of `h` used). `None` if a pivot is
/// below `PIVOT_MIN`.
#[inline(always)]
pub(super) fn chol_solve<const M: usize>(h: &[[f64; M]; M], rhs: &[f64; M]) -> Option<[f64; M]> {
    let mut l = [[0.0; M]; M];
    for j in 0..M {
        let mut d = h[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if !(d > PIVOT_MIN) {
            return None;
        }
        let dj = d.sqrt();
        l[j][j] = dj;
        let inv = 1.0 / dj;
        for i in (j + 1)..M {
            let mut s = h[i][j];
            for k in 0..j {
                s -= l[i][k] * l[j][k];
            }
            l[i][j] = s * inv;
        }
    }
    let mut y = [0.0; M];
    for i in 0..M {
        let mut s = rhs[i];
        for k in 0..i {
            s -= l[i][k] * y[k];
        }
        y[i] = s / l[i][i];
    }
    for i in (0..M).rev() {
        let mut s = y[i];
        for k in (i + 1)..M {
            s -= l[k][i] * y[k];
        }
        y[i] = s / l[i][i];
    }
    Some(y)
}

/// Solves the consistent PSD system `G ν = c` by Cholesky, dropping pivots below
/// `1e-14 · max diag` (exactly dependent rows, up to rounding; those components of `ν` are
/// zero). For a consistent system this is an exact solution even when `G` is singular.
pub(super) fn psd_solve<const M: usize>(g: &[[f64; M]; M], c: &[f64; M]) -> [f64; M] {
    let mut dmax = 0.0f64;
    for j in 0..M {
        dmax = dmax.max(g[j][j]);
    }
    let mut l = [[0.0; M]; M];
    let mut keep = [false; M];
    for j in 0..M {
        let mut d = g[j][j];
        for k in 0..j {
            d -= l[j][k] * l[j][k];
        }
        if d > 1e-14 * dmax && d > 0.0 {
            keep[j] = true;
            let dj = d.sqrt();
            l[j][j] = dj;
            for i in (j + 1)..M {
                let mut s = g[i][j];
                for k in 0..j {
                    s -= l[i][k] * l[j][k];
                }
                l[i][j] = s / dj;
            }
        }
    }
    let mut y = [0.0; M];
    for i in 0..M {
        if keep[i] {
            let mut s = c[i];
            for k in 0..i {
                s -= l[i][k] * y[k];
            }
            y[i] = s / l[i][i];
        }
    }
    for i in (0..M).rev() {
        if keep[i] {
            let mut s = y[i];
            for k in (i + 1)..M {
                s -= l[k][i] * y[k];
            }
            y[i] = s / l[i][i];
        }
    }
    y
}

/// Euclidean norm `‖r‖₂`.
pub(super) fn norm<const M: usize>(r: &[f64; M]) -> f64 {
    let mut s = 0.0;
    for &v in r {
        s += v * v;
    }
    s.sqrt()
}

/// Whether `|r_j| ≤ tol_j` on every row (only on the rows flagged in `only_active`, if given);
/// false on NaN.
pub(super) fn within<const M: usize>(
    r: &[f64; M],
    tol: &[f64; M],
    only_active: Option<&[bool; M]>,
) -> bool {
    for j in 0..M {
        if only_active.is_some_and(|a| !a[j]) {
            continue;
        }
        if !(r[j].abs() <= tol[j]) {
            return false;
        }
    }
    true
}
