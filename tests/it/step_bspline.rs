//! B-spline curves and surfaces as a STEP file states them, evaluated here (de Boor's algorithm,
//! independent of the library's `geom::bspline`), for tests/it/step.rs: points along a
//! B_SPLINE_CURVE_WITH_KNOTS, and the volume share of a B_SPLINE_SURFACE_WITH_KNOTS of degree
//! 3 × 1 bounded by its whole parameter rectangle.

pub type V3 = [f64; 3];

/// A clamped B-spline curve: degree, full knot vector, control points.
#[derive(Clone, Debug)]
pub struct Spline {
    pub degree: usize,
    pub knots: Vec<f64>,
    pub points: Vec<V3>,
}

/// The parenthesised lists at the top level of an entity's parameters, after the name.
pub fn lists(args: &str) -> Vec<String> {
    let inner = &args[1..args.len() - 1];
    let (mut depth, mut start, mut out) = (0, 0, Vec::new());
    for (i, c) in inner.char_indices() {
        match c {
            '(' => {
                if depth == 0 {
                    start = i;
                }
                depth += 1;
            }
            ')' => {
                depth -= 1;
                if depth == 0 {
                    out.push(inner[start..=i].to_string());
                }
            }
            _ => {}
        }
    }
    out
}

/// The numbers of a flat list `(a,b,…)`.
pub fn numbers(list: &str) -> Vec<f64> {
    list.trim_matches(|c| c == '(' || c == ')')
        .split(',')
        .map(|x| x.trim().parse().expect("number"))
        .collect()
}

/// The full knot vector from multiplicities and distinct knots.
pub fn knot_vector(mults: &str, knots: &str) -> Vec<f64> {
    numbers(mults)
        .iter()
        .zip(numbers(knots))
        .flat_map(|(&m, k)| std::iter::repeat_n(k, m as usize))
        .collect()
}

impl Spline {
    /// The point at `u` (de Boor).
    pub fn at(&self, u: f64) -> V3 {
        let p = self.degree;
        let n = self.points.len();
        let mut s = p;
        while s + 1 < n && u >= self.knots[s + 1] {
            s += 1;
        }
        let mut d: Vec<V3> = (0..=p).map(|j| self.points[s - p + j]).collect();
        for r in 1..=p {
            for j in (r..=p).rev() {
                let i = s - p + j;
                let den = self.knots[i + p + 1 - r] - self.knots[i];
                let a = if den == 0.0 {
                    0.0
                } else {
                    (u - self.knots[i]) / den
                };
                d[j] = lerp(d[j - 1], d[j], a);
            }
        }
        d[p]
    }

    /// The derivative curve (degree − 1).
    pub fn derivative(&self) -> Spline {
        let p = self.degree;
        let points = (0..self.points.len() - 1)
            .map(|i| {
                let den = self.knots[i + p + 1] - self.knots[i + 1];
                let k = if den == 0.0 { 0.0 } else { p as f64 / den };
                let (a, b) = (self.points[i], self.points[i + 1]);
                [k * (b[0] - a[0]), k * (b[1] - a[1]), k * (b[2] - a[2])]
            })
            .collect();
        Spline {
            degree: p - 1,
            knots: self.knots[1..self.knots.len() - 1].to_vec(),
            points,
        }
    }

    /// The distinct knots (span ends).
    pub fn breaks(&self) -> Vec<f64> {
        let mut k = self.knots.clone();
        k.dedup();
        k
    }

    /// Points from the first knot to the last, `per_span` per knot span plus the end.
    pub fn samples(&self, per_span: usize) -> Vec<V3> {
        let b = self.breaks();
        let mut out = Vec::new();
        for w in b.windows(2) {
            for j in 0..per_span {
                out.push(self.at(w[0] + (w[1] - w[0]) * j as f64 / per_span as f64));
            }
        }
        out.push(self.points[self.points.len() - 1]);
        out
    }
}

pub fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn lerp(a: V3, b: V3, t: f64) -> V3 {
    [
        a[0] + t * (b[0] - a[0]),
        a[1] + t * (b[1] - a[1]),
        a[2] + t * (b[2] - a[2]),
    ]
}

/// (1/3)∫∫ P·(P_u × P_v) du dv over the whole surface P(u, v) = (1 − v)A(u) + vB(u): Gauss
/// rules of 5 points per knot span in u (the integrand is a polynomial of degree 8 there) and 2
/// in v (degree 2), both exact.
pub fn ruled_volume(a: &Spline, b: &Spline) -> f64 {
    const G5: [(f64, f64); 5] = [
        (0.0, 0.568_888_888_888_888_9),
        (-0.538_469_310_105_683, 0.478_628_670_499_366_5),
        (0.538_469_310_105_683, 0.478_628_670_499_366_5),
        (-0.906_179_845_938_664, 0.236_926_885_056_189_1),
        (0.906_179_845_938_664, 0.236_926_885_056_189_1),
    ];
    let g2 = [0.5 - 0.5 / 3f64.sqrt(), 0.5 + 0.5 / 3f64.sqrt()];
    let (da, db) = (a.derivative(), b.derivative());
    let mut sum = 0.0;
    for w in a.breaks().windows(2) {
        let (mid, half) = (0.5 * (w[0] + w[1]), 0.5 * (w[1] - w[0]));
        for (x, wu) in G5 {
            let u = mid + half * x;
            let (pa, pb, ta, tb) = (a.at(u), b.at(u), da.at(u), db.at(u));
            let pv = [pb[0] - pa[0], pb[1] - pa[1], pb[2] - pa[2]];
            for v in g2 {
                let p = lerp(pa, pb, v);
                let pu = lerp(ta, tb, v);
                sum += wu * half * 0.5 * dot(p, cross(pu, pv));
            }
        }
    }
    sum / 3.0
}

#[test]
fn a_cylinder_as_a_ruled_spline_has_the_volume_share_of_its_side() {
    // The unit circle's quarter from (1, 0) to (0, 1) as the cubic Bézier with handles k = 0.5523
    // (close to the circle), ruled from z = 0 to z = 2: its share (1/3)∫ p·n dA is that of the
    // quarter cylinder, r·area/3 = (1/3)·1·(π/2 · 2), to the Bézier's radial error (< 3e-4).
    let k = 0.552_284_749_831;
    let quarter = |z: f64| Spline {
        degree: 3,
        knots: vec![0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0, 1.0],
        points: vec![[1.0, 0.0, z], [1.0, k, z], [k, 1.0, z], [0.0, 1.0, z]],
    };
    let v = ruled_volume(&quarter(0.0), &quarter(2.0));
    let want = std::f64::consts::PI / 3.0;
    assert!((v - want).abs() < 1e-3 * want, "{v} vs {want}");
}
