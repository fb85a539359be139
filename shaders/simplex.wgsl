// Simplex noise with analytic gradients, webgl-noise `noise3D.glsl` and `noise4D.glsl`
// (Ian McEwan, Ashima Arts; MIT), as the original's vertex shaders used them, for the
// `pixel` shading mode: the exact shell normal evaluated per fragment, as the paper's
// discussion proposes. The same hash, gradients and scales as `src/noise/simplex3.rs` and
// `simplex4.rs`, with the same tie rule (snoise3's third comparison false on the triple
// tie x0.x = x0.y = x0.z only); loaded after `noise.wgsl` (mod289, permute, Taylor inverse
// square root). The gradient of sum m^4 (g.x), m = max(0.6 - |x|^2, 0), is
// sum (m^4 g - 8 m^3 (g.x) x).

// 3D simplex noise: vec4(value, d value / dv).
fn snoise3_grad(v: vec3<f32>) -> vec4<f32> {
    let cx = 1.0 / 6.0;
    let cy = 1.0 / 3.0;
    var i = floor(v + dot(v, vec3<f32>(cy)));
    let x0 = v - i + dot(i, vec3<f32>(cx));
    let g0 = select(vec3<f32>(0.0), vec3<f32>(1.0), x0.xyz >= x0.yzx);
    let g = vec3<f32>(g0.x, g0.y, g0.z * (1.0 - g0.x * g0.y));
    let l = 1.0 - g;
    let i1 = min(g.xyz, l.zxy);
    let i2 = max(g.xyz, l.zxy);
    let x1 = x0 - i1 + cx;
    let x2 = x0 - i2 + cy;
    let x3 = x0 - 0.5;
    i = mod289_3(i);
    let p = permute4(permute4(permute4(
        i.z + vec4<f32>(0.0, i1.z, i2.z, 1.0))
        + i.y + vec4<f32>(0.0, i1.y, i2.y, 1.0))
        + i.x + vec4<f32>(0.0, i1.x, i2.x, 1.0));
    let n_ = 0.142857142857;
    let ns = vec3<f32>(2.0 * n_, 0.5 * n_ - 1.0, n_);
    let j = p - 49.0 * floor(p * ns.z * ns.z);
    let x_ = floor(j * ns.z);
    let y_ = floor(j - 7.0 * x_);
    let x = x_ * ns.x + ns.yyyy;
    let y = y_ * ns.x + ns.yyyy;
    let h = 1.0 - abs(x) - abs(y);
    let b0 = vec4<f32>(x.xy, y.xy);
    let b1 = vec4<f32>(x.zw, y.zw);
    let s0 = floor(b0) * 2.0 + 1.0;
    let s1 = floor(b1) * 2.0 + 1.0;
    let sh = -step4(h, vec4<f32>(0.0));
    let a0 = b0.xzyw + s0.xzyw * sh.xxyy;
    let a1 = b1.xzyw + s1.xzyw * sh.zzww;
    var gs = array<vec3<f32>, 4>(
        vec3<f32>(a0.xy, h.x),
        vec3<f32>(a0.zw, h.y),
        vec3<f32>(a1.xy, h.z),
        vec3<f32>(a1.zw, h.w),
    );
    let norm = taylor_inv_sqrt4(vec4<f32>(
        dot(gs[0], gs[0]), dot(gs[1], gs[1]), dot(gs[2], gs[2]), dot(gs[3], gs[3])));
    let xs = array<vec3<f32>, 4>(x0, x1, x2, x3);
    var value = 0.0;
    var grad = vec3<f32>(0.0);
    for (var c = 0; c < 4; c++) {
        let gc = gs[c] * norm[c];
        let xc = xs[c];
        let m = max(0.6 - dot(xc, xc), 0.0);
        let m2 = m * m;
        let gx = dot(gc, xc);
        value += m2 * m2 * gx;
        grad += m2 * m2 * gc - 8.0 * m2 * m * gx * xc;
    }
    return 42.0 * vec4<f32>(value, grad);
}

fn grad4(j: f32, ip: vec4<f32>) -> vec4<f32> {
    var p: vec4<f32>;
    let pxyz = floor(fract(vec3<f32>(j) * ip.xyz) * 7.0) * ip.z - 1.0;
    let pw = 1.5 - dot(abs(pxyz), vec3<f32>(1.0));
    let s = select(vec4<f32>(0.0), vec4<f32>(1.0), vec4<f32>(pxyz, pw) < vec4<f32>(0.0));
    return vec4<f32>(pxyz + (s.xyz * 2.0 - 1.0) * s.www, pw);
}

// The value and gradient of one 4D simplex corner.
fn corner4(g: vec4<f32>, x: vec4<f32>) -> array<vec4<f32>, 2> {
    let m = max(0.6 - dot(x, x), 0.0);
    let m2 = m * m;
    let gx = dot(g, x);
    return array<vec4<f32>, 2>(vec4<f32>(m2 * m2 * gx), m2 * m2 * g - 8.0 * m2 * m * gx * x);
}

// 4D simplex noise: the value, and d value / dv.
struct Noise4 {
    value: f32,
    grad: vec4<f32>,
}

fn snoise4_grad(v: vec4<f32>) -> Noise4 {
    let c = vec4<f32>(0.138196601125011, 0.276393202250021, 0.414589803375032, -0.447213595499958);
    let f4 = 0.309016994374947451;
    var i = floor(v + dot(v, vec4<f32>(f4)));
    let x0 = v - i + dot(i, c.xxxx);
    let is_x = select(vec3<f32>(0.0), vec3<f32>(1.0), x0.xxx >= x0.yzw);
    let is_yz = select(vec3<f32>(0.0), vec3<f32>(1.0), x0.yyz >= x0.zww);
    var i0: vec4<f32>;
    i0.x = is_x.x + is_x.y + is_x.z;
    i0 = vec4<f32>(i0.x, 1.0 - is_x);
    i0.y += is_yz.x + is_yz.y;
    i0.z += 1.0 - is_yz.x;
    i0.w += 1.0 - is_yz.y;
    i0.z += is_yz.z;
    i0.w += 1.0 - is_yz.z;
    let i3 = clamp(i0, vec4<f32>(0.0), vec4<f32>(1.0));
    let i2 = clamp(i0 - 1.0, vec4<f32>(0.0), vec4<f32>(1.0));
    let i1 = clamp(i0 - 2.0, vec4<f32>(0.0), vec4<f32>(1.0));
    let x1 = x0 - i1 + c.xxxx;
    let x2 = x0 - i2 + c.yyyy;
    let x3 = x0 - i3 + c.zzzz;
    let x4 = x0 + c.wwww;
    i = mod289_4(i);
    let j0 = permute4(permute4(permute4(permute4(vec4<f32>(i.w)) + i.z) + i.y) + i.x).x;
    let j1 = permute4(permute4(permute4(permute4(
        i.w + vec4<f32>(i1.w, i2.w, i3.w, 1.0))
        + i.z + vec4<f32>(i1.z, i2.z, i3.z, 1.0))
        + i.y + vec4<f32>(i1.y, i2.y, i3.y, 1.0))
        + i.x + vec4<f32>(i1.x, i2.x, i3.x, 1.0));
    let ip = vec4<f32>(1.0 / 294.0, 1.0 / 49.0, 1.0 / 7.0, 0.0);
    var gs = array<vec4<f32>, 5>(
        grad4(j0, ip), grad4(j1.x, ip), grad4(j1.y, ip), grad4(j1.z, ip), grad4(j1.w, ip));
    let norm = taylor_inv_sqrt4(vec4<f32>(
        dot(gs[0], gs[0]), dot(gs[1], gs[1]), dot(gs[2], gs[2]), dot(gs[3], gs[3])));
    gs[0] *= norm.x;
    gs[1] *= norm.y;
    gs[2] *= norm.z;
    gs[3] *= norm.w;
    gs[4] *= taylor_inv_sqrt4(vec4<f32>(dot(gs[4], gs[4]))).x;
    let xs = array<vec4<f32>, 5>(x0, x1, x2, x3, x4);
    var out: Noise4;
    out.value = 0.0;
    out.grad = vec4<f32>(0.0);
    for (var k = 0; k < 5; k++) {
        let r = corner4(gs[k], xs[k]);
        out.value += r[0].x;
        out.grad += r[1];
    }
    out.value *= 49.0;
    out.grad *= 49.0;
    return out;
}
