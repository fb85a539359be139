//! `lab op-count`: how many vector operations the paper's noise needs per sample, by kind,
//! as each kernel variant computes it (PERFORMANCE.md, "Noise per instruction set"). A
//! `Real` that counts instead of computing runs each kernel once: a lane's operations are
//! every lane's, so the count is per sample at any width.

use little_planet::noise::{snoise3_r, snoise4_r};
use little_planet::simd::Real;
use std::cell::RefCell;
use std::ops::{Add, Mul, Neg, Sub};

thread_local! {
    static OPS: RefCell<std::collections::BTreeMap<&'static str, usize>> = RefCell::default();
}

fn count(kind: &'static str, n: usize) {
    OPS.with(|o| *o.borrow_mut().entry(kind).or_default() += n);
}

/// One lane's value, counted; `TABLE` is the variant's gradient source.
#[derive(Clone, Copy)]
struct Ops<const TABLE: bool>(f32);

impl<const T: bool> Add for Ops<T> {
    type Output = Self;
    fn add(self, o: Self) -> Self {
        count("add/sub/mul", 1);
        Ops(self.0 + o.0)
    }
}
impl<const T: bool> Sub for Ops<T> {
    type Output = Self;
    fn sub(self, o: Self) -> Self {
        count("add/sub/mul", 1);
        Ops(self.0 - o.0)
    }
}
impl<const T: bool> Mul for Ops<T> {
    type Output = Self;
    fn mul(self, o: Self) -> Self {
        count("add/sub/mul", 1);
        Ops(self.0 * o.0)
    }
}
impl<const T: bool> Neg for Ops<T> {
    type Output = Self;
    fn neg(self) -> Self {
        count("add/sub/mul", 1);
        Ops(-self.0)
    }
}

impl<const T: bool> Real for Ops<T> {
    const TABLE_GRADIENTS: bool = T;
    fn splat(v: f32) -> Self {
        Ops(v)
    }
    fn floor(self) -> Self {
        count("floor", 1);
        Ops(Real::floor(self.0))
    }
    fn abs(self) -> Self {
        count("abs/min/max", 1);
        Ops(self.0.abs())
    }
    fn max(self, o: Self) -> Self {
        count("abs/min/max", 1);
        Ops(Real::max(self.0, o.0))
    }
    fn min(self, o: Self) -> Self {
        count("abs/min/max", 1);
        Ops(Real::min(self.0, o.0))
    }
    fn div(self, o: Self) -> Self {
        count("div/sqrt", 1);
        Ops(self.0 / o.0)
    }
    fn sqrt(self) -> Self {
        count("div/sqrt", 1);
        Ops(self.0.sqrt())
    }
    fn ge(self, o: Self) -> Self {
        count("compare (2 on AVX2: cmp, and)", 1);
        Ops(Real::ge(self.0, o.0))
    }
    fn gt(self, o: Self) -> Self {
        count("compare (2 on AVX2: cmp, and)", 1);
        Ops(Real::gt(self.0, o.0))
    }
    fn select(self, a: Self, b: Self) -> Self {
        count("select (2 on AVX2: cmp, blend)", 1);
        Ops(Real::select(self.0, a.0, b.0))
    }
    fn mul_add_exact(self, a: Self, b: Self) -> Self {
        count("fma", 1);
        Ops(self.0 * a.0 + b.0)
    }
    fn lookup<const K: usize>(self, table: &[[f32; 4]]) -> [Self; K] {
        // Every vector reads a corner's entry as one row load a lane and a transpose of
        // K components (`transpose4!` in `simd`): lane-count loads and K + 4 shuffles.
        count("table reads (a corner: a row a lane, then a transpose)", 1);
        count("table index (clamp, convert, shift, store)", 5);
        Real::lookup::<K>(self.0, table).map(Ops)
    }
}

fn report(name: &str, f: impl FnOnce()) {
    OPS.with(|o| o.borrow_mut().clear());
    f();
    OPS.with(|o| {
        let o = o.borrow();
        let total: usize = o.values().sum();
        let parts: Vec<String> = o.iter().map(|(k, v)| format!("{k} {v}")).collect();
        println!("{name}: {total} operations a sample: {}", parts.join(", "));
    });
}

pub fn op_count() {
    let p = [1.3, -2.7, 40.1, 0.25].map(Ops::<true>);
    let q = [1.3, -2.7, 40.1, 0.25].map(Ops::<false>);
    report("snoise3, table gradients", || {
        snoise3_r([p[0], p[1], p[2]]);
    });
    report("snoise3, computed gradients", || {
        snoise3_r([q[0], q[1], q[2]]);
    });
    report("snoise4, table gradients", || {
        snoise4_r(p);
    });
    report("snoise4, computed gradients", || {
        snoise4_r(q);
    });
}
