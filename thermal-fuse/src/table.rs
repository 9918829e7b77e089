//! Piecewise-linear property tables `(temperature K, value)`, interpolated linearly and held
//! constant beyond their ends, and the specific enthalpy that a specific-heat table integrates to.

/// A property tabulated against temperature: `(T in K, value)` pairs in increasing `T`.
///
/// Between points the value is interpolated linearly; outside the table it is held at the
/// nearest end value (no extrapolation, so a table never yields a negative property).
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(feature = "serde", derive(serde::Serialize))]
pub struct Table {
    /// `(temperature K, value)` pairs, strictly increasing in temperature, at least one pair.
    pub points: &'static [(f64, f64)],
}

impl Table {
    /// The interpolated value at `t_k` (K).
    pub fn eval(&self, t_k: f64) -> f64 {
        let p = self.points;
        if t_k <= p[0].0 {
            return p[0].1;
        }
        for w in p.windows(2) {
            let (t0, v0) = w[0];
            let (t1, v1) = w[1];
            if t_k <= t1 {
                return v0 + (v1 - v0) * (t_k - t0) / (t1 - t0);
            }
        }
        p[p.len() - 1].1
    }

    /// `integral_{t_a}^{t_b} value(T) dT` (value x K), exact for the piecewise-linear
    /// interpolant (with the constant end extensions). For a specific-heat table this is the
    /// sensible enthalpy change in J/kg.
    pub fn integral(&self, t_a: f64, t_b: f64) -> f64 {
        if t_b < t_a {
            return -self.integral(t_b, t_a);
        }
        self.antiderivative(t_b) - self.antiderivative(t_a)
    }

    /// Antiderivative measured from the first table temperature.
    fn antiderivative(&self, t_k: f64) -> f64 {
        let p = self.points;
        if t_k <= p[0].0 {
            return p[0].1 * (t_k - p[0].0);
        }
        let mut acc = 0.0;
        for w in p.windows(2) {
            let (t0, v0) = w[0];
            let (t1, v1) = w[1];
            if t_k <= t1 {
                let v = v0 + (v1 - v0) * (t_k - t0) / (t1 - t0);
                return acc + 0.5 * (v0 + v) * (t_k - t0);
            }
            acc += 0.5 * (v0 + v1) * (t1 - t0);
        }
        let (tn, vn) = p[p.len() - 1];
        acc + vn * (t_k - tn)
    }

    /// Inverse of [`Table::integral`] from `t_a`: the temperature `T` with
    /// `integral(t_a, T) = q`. Requires a strictly positive table (specific heat), so the
    /// antiderivative is strictly increasing.
    pub fn inverse_integral(&self, t_a: f64, q: f64) -> f64 {
        let target = self.antiderivative(t_a) + q;
        let p = self.points;
        if target <= 0.0 {
            return p[0].0 + target / p[0].1;
        }
        let mut acc = 0.0;
        for w in p.windows(2) {
            let (t0, v0) = w[0];
            let (t1, v1) = w[1];
            let seg = 0.5 * (v0 + v1) * (t1 - t0);
            if target <= acc + seg {
                // Solve v0 x + 0.5 s x^2 = r for x = T - t0, s the slope.
                let r = target - acc;
                let s = (v1 - v0) / (t1 - t0);
                let x = if s.abs() < 1e-300 {
                    r / v0
                } else {
                    // Numerically stable root of 0.5 s x^2 + v0 x - r = 0.
                    2.0 * r / (v0 + (v0 * v0 + 2.0 * s * r).sqrt())
                };
                return t0 + x;
            }
            acc += seg;
        }
        let (tn, vn) = p[p.len() - 1];
        tn + (target - acc) / vn
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const T: Table = Table { points: &[(300.0, 400.0), (500.0, 600.0), (900.0, 600.0)] };

    #[test]
    fn interpolates_and_clamps() {
        assert_eq!(T.eval(100.0), 400.0);
        assert!((T.eval(400.0) - 500.0).abs() < 1e-12);
        assert_eq!(T.eval(2000.0), 600.0);
    }

    #[test]
    fn integral_matches_trapezoid_closed_form() {
        // 300..500: mean 500 x 200 K = 1e5; 500..700: 600 x 200 = 1.2e5.
        assert!((T.integral(300.0, 700.0) - 2.2e5).abs() < 1e-6);
        // Below the table: constant 400.
        assert!((T.integral(200.0, 300.0) - 4.0e4).abs() < 1e-6);
        assert!((T.integral(700.0, 300.0) + 2.2e5).abs() < 1e-6);
    }

    #[test]
    fn inverse_integral_round_trips() {
        for &(a, b) in &[(250.0, 280.0), (300.0, 350.0), (320.0, 880.0), (293.0, 1500.0)] {
            let q = T.integral(a, b);
            let back = T.inverse_integral(a, q);
            assert!((back - b).abs() < 1e-9, "{a} {b} -> {back}");
        }
    }
}
