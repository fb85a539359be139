// The original's shading, shell by shell (`MODEL.md`), with the shading
// normal switchable between the mesh's CPU normals and the paper's screen-space derivative
// normal `normalize(cross(dFdx(q), dFdy(q)))`. Loaded after `noise.wgsl` (cnoise3).
//
// Colours are display (sRGB-encoded) values, as in the original's WebGL shaders, and are
// blended as such; `fb_decode` converts them when the target is an sRGB format so the
// stored bytes stay the same.

// `Material`, `Fields`, `View`, the `SHELL_*` and `SHADING_*` codes, the radii and
// `OCTAVES` with their `OCTAVE_WEIGHTS` come from the generated prelude (`src/render/wgsl.rs`).

// The 4D noise with gradient at `x` (time coordinate `x.w`), cross-faded with the second
// window (time coordinate `w_b`) where the loop asks for it.
fn faded_noise4(x: vec4<f32>, w_b: f32) -> Noise4 {
    let a = snoise4_grad(x);
    let fd = view.fields.fade;
    if (fd.y == 0.0) {
        return a;
    }
    let b = snoise4_grad(vec4<f32>(x.xyz, w_b));
    return Noise4(fd.x * a.value + fd.y * b.value, fd.x * a.grad + fd.y * b.grad);
}

@group(0) @binding(0) var<uniform> view: View;
// The rings' 1D texture (`shells::rings::ring_texels`): display colour, straight opacity.
@group(0) @binding(1) var ring_texture: texture_2d<f32>;
@group(0) @binding(2) var ring_sampler: sampler;

// The axial tilt (`shells::Tilt`): the meshes are tilted, the fields are the untilted
// planet's, so a fragment's point is untilted before a field is evaluated at it and the
// field's normal tilted back.
fn untilt(q: vec3<f32>) -> vec3<f32> {
    if view.tilt.z == 0.0 {
        return q;
    }
    let c = view.tilt.x;
    let s = view.tilt.y;
    return vec3<f32>(q.x, c * q.y + s * q.z, c * q.z - s * q.y);
}

fn tilt(v: vec3<f32>) -> vec3<f32> {
    if view.tilt.z == 0.0 {
        return v;
    }
    let c = view.tilt.x;
    let s = view.tilt.y;
    return vec3<f32>(v.x, c * v.y - s * v.z, s * v.y + c * v.z);
}

// The rings' texel at distance r from the centre (transparent beyond their radii).
fn ring_texel(r: f32) -> vec4<f32> {
    let u = (r - view.rings.x) / (view.rings.y - view.rings.x);
    if u < 0.0 || u > 1.0 {
        return vec4<f32>(0.0);
    }
    return textureSampleLevel(ring_texture, ring_sampler, vec2<f32>(u, 0.5), 0.0);
}

// The light reaching point p through the rings: the ray to the sun meets the ring plane
// (normal n) at p - (p.n)/(L.n) L, where the rings' opacity takes its share.
fn ring_shadow(p: vec3<f32>) -> f32 {
    if view.rings.z == 0.0 {
        return 1.0;
    }
    let n = tilt(vec3<f32>(0.0, 1.0, 0.0));
    let l = light_dir(p);
    let ln = dot(l, n);
    if abs(ln) < 1e-6 {
        return 1.0;
    }
    let t = -dot(p, n) / ln;
    if t <= 0.0 {
        return 1.0;
    }
    return 1.0 - ring_texel(length(p + t * l)).a;
}

// The planet's shadow on a ring point p: behind the planet from the sun (p.L < 0) and
// within its radius of the line through the centre along L.
fn planet_shadow(p: vec3<f32>, l: vec3<f32>) -> f32 {
    let pl = dot(p, l);
    return select(1.0, 0.0, pl < 0.0 && length(p - pl * l) < PLANET_RADIUS);
}

struct VsIn {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    // Ground: x = elevation e, y = pole coordinate t (1 north, 0 south). Probe: x = shell id.
    @location(2) aux: vec2<f32>,
}

struct VsOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) q: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) aux: vec2<f32>,
}

@vertex
fn vs_main(v: VsIn) -> VsOut {
    var out: VsOut;
    out.clip = view.view_proj * vec4<f32>(v.position, 1.0);
    out.q = v.position;
    out.normal = v.normal;
    out.aux = v.aux;
    return out;
}

// The sun: the mesh is centred on the origin, its node at the light.
@vertex
fn vs_sun(v: VsIn) -> VsOut {
    var out: VsOut;
    let q = v.position + view.light.xyz;
    out.clip = view.view_proj * vec4<f32>(q, 1.0);
    out.q = q;
    out.normal = v.normal;
    out.aux = v.aux;
    return out;
}

// Wireframe lines, pulled 0.1% of the way to the camera so they win the depth test
// against their own triangles.
@vertex
fn vs_wire(v: VsIn) -> VsOut {
    var out: VsOut;
    let q = mix(v.position, view.eye.xyz, 0.001);
    out.clip = view.view_proj * vec4<f32>(q, 1.0);
    out.q = q;
    out.normal = v.normal;
    out.aux = v.aux;
    return out;
}

// The paper's derivative normal, turned to face the camera: WebGPU's framebuffer y runs
// down where GL's runs up, which flips the cross product's sign relative to the paper.
fn dfdx_normal(q: vec3<f32>) -> vec3<f32> {
    let n = cross(dpdx(q), dpdy(q));
    let len = length(n);
    if len == 0.0 {
        return normalize(view.eye.xyz - q);
    }
    let m = n / len;
    return select(m, -m, dot(m, view.eye.xyz - q) < 0.0);
}

// The exact unit normal of the shell `q = p + n d(p)` over the radius-r sphere at
// direction n, with g the 3D gradient of d at p = r n (`shells::exact_normal`).
fn exact_normal(n: vec3<f32>, r: f32, d: f32, g: vec3<f32>) -> vec3<f32> {
    return normalize(n - (r / (r + d)) * (g - dot(g, n) * n));
}

// The `pixel` mode's normal: the shell's field and its analytic gradient evaluated at the
// fragment's direction, as `GroundField`, `WaterField` and `CloudField` do on the CPU.
// The atmosphere and the sun keep `fallback`, their (exact) sphere normal.
fn pixel_normal(q: vec3<f32>, shell: u32, fallback: vec3<f32>) -> vec3<f32> {
    switch shell {
        case SHELL_GROUND, SHELL_WATER, SHELL_CLOUDS: {
            return tilt(field_normal(untilt(q), shell));
        }
        default: {
            return fallback;
        }
    }
}

// The exact normal of the untilted shell's field at point q.
fn field_normal(q: vec3<f32>, shell: u32) -> vec3<f32> {
    let n = normalize(q);
    let f = view.fields;
    switch shell {
        case SHELL_GROUND: {
            // A gas giant's ground is the sphere.
            if view.gas.w > 0.5 {
                return n;
            }
            let p = n * PLANET_RADIUS;
            var e = 0.0;
            var g = vec3<f32>(0.0);
            for (var k = 0u; k < OCTAVES; k++) {
                let fk = f.frequencies[k / 4u][k % 4u];
                let s = snoise3_grad(fk * p + f.ground.xyz);
                let w = OCTAVE_WEIGHTS[k];
                e += w * s.x;
                g += (w * fk) * s.yzw;
            }
            return exact_normal(n, PLANET_RADIUS, f.ground.w * e, f.ground.w * g);
        }
        case SHELL_WATER: {
            let p = n * PLANET_RADIUS;
            let k = f.water.y;
            let x = vec4<f32>(k * p, f.water.z) + f.water_offset;
            let s = faded_noise4(x, f.fade.z + f.water_offset.w);
            let d = f.water.x * s.value + f.water.w;
            return exact_normal(n, PLANET_RADIUS, d, (f.water.x * k) * s.grad.xyz);
        }
        case SHELL_CLOUDS: {
            let p = n * CLOUD_RADIUS;
            let cv = f.clouds.x;
            let x = vec4<f32>(cv * p, f.clouds.y) + f.cloud_offset;
            let s = faded_noise4(x, f.fade.w + f.cloud_offset.w);
            let h = f.clouds.z;
            return exact_normal(n, CLOUD_RADIUS, s.value * h, (cv * h) * s.grad.xyz);
        }
        default: {
            return n;
        }
    }
}

// The shading normal of this pixel of `shell` under the current mode. The derivative
// normal is computed in uniform control flow (derivatives must be), then one is chosen.
fn shading_normal(v: VsOut, shell: u32) -> vec3<f32> {
    let d = dfdx_normal(v.q);
    let c = normalize(v.normal);
    let mode = view.modes.x;
    if mode == SHADING_PIXEL {
        return pixel_normal(v.q, shell, c);
    }
    let use_dfdx = mode == SHADING_DFDX || (mode == SHADING_SPLIT && v.clip.x >= view.viewport.z);
    return select(c, d, use_dfdx);
}

fn light_dir(q: vec3<f32>) -> vec3<f32> {
    return normalize(view.light.xyz - q);
}

// Phong with the mirrored light direction and clamped dot products, as water, clouds and
// the atmosphere used it.
fn phong(q: vec3<f32>, n: vec3<f32>, m: Material) -> vec4<f32> {
    let l = light_dir(q);
    let v = normalize(view.eye.xyz - q);
    let r = 2.0 * dot(n, l) * n - l;
    let shadow = ring_shadow(q);
    let kd = max(dot(n, l), 0.0) * shadow;
    let ks = pow(max(dot(r, v), 0.0), m.diffuse.a) * shadow;
    return output(m.ambient.rgb + kd * m.diffuse.rgb + ks * m.specular.rgb, m.ambient.a);
}

fn srgb_to_linear(c: vec3<f32>) -> vec3<f32> {
    let lo = c / SRGB_SLOPE;
    let hi = pow((c + SRGB_OFFSET) / SRGB_SCALE, vec3<f32>(SRGB_GAMMA));
    return select(hi, lo, c <= vec3<f32>(SRGB_DISPLAY_KNEE));
}

fn output(rgb: vec3<f32>, a: f32) -> vec4<f32> {
    let c = clamp(rgb, vec3<f32>(0.0), vec3<f32>(1.0));
    if view.modes.y == TARGET_SRGB {
        return vec4<f32>(srgb_to_linear(c), a);
    }
    return vec4<f32>(c, a);
}

// GLSL smoothstep, defined also for e0 > e1 (the pole rule uses that).
fn sstep(e0: f32, e1: f32, x: f32) -> f32 {
    let h = clamp((x - e0) / (e1 - e0), 0.0, 1.0);
    return h * h * (3.0 - 2.0 * h);
}

// The weight at elevation e of the colour band ab d + o (band altitude d, sea level o) with
// blend width w.
fn band(ab: vec2<f32>, d: f32, o: f32, w: f32, e: f32) -> f32 {
    let a = ab.x * d + o;
    let b = ab.y * d + o;
    return sstep(a - w, a, e) - sstep(b - w, b, e);
}

// The pole rule (`GroundField::is_pole_r`): 1 where the ice cap is, at colour noise c and
// pole coordinate t.
fn pole(c: f32, t: f32) -> f32 {
    let p = view.ground.y;
    let pd = sstep(0.5 - p, 0.0, abs(0.5 - t)) + (p / 2.0) * c;
    return select(0.0, 1.0, p > pd);
}

// The original's ground colour at displaced point q with elevation e and pole coordinate t,
// per pixel: the same formulas as `GroundField::color_srgb` on the CPU, with its palette
// (`shells::ground::palette`, the prelude's GROUND_*).
fn ground_color(q: vec3<f32>, e: f32, t: f32) -> vec3<f32> {
    let c = cnoise3(q);
    let forest = vec3<f32>(0.0, GROUND_FOREST + GROUND_FOREST_NOISE * cnoise3(GROUND_FOREST_SCALE * q), 0.0);
    let dim = 1.0 - GROUND_DIM * c;
    // The grey palette (view.ground.w = 1): one grey, dimmed as rock is.
    if view.ground.w > 0.5 {
        return clamp(vec3<f32>(GROUND_GREY * dim), vec3<f32>(0.0), vec3<f32>(1.0));
    }
    let sand = GROUND_SAND * dim;
    let rock = vec3<f32>(GROUND_ROCK) * dim;
    let snow = vec3<f32>(1.0 - GROUND_SNOW_DIM * c);

    let d = view.ground.z;
    let o = view.ground.x;
    let w = GROUND_BLEND * d;
    var w_sand = sstep(GROUND_SAND_BAND.x * d, GROUND_SAND_BAND.y * d, e);
    var w_ground = band(GROUND_FOREST_BAND, d, o, w, e);
    var w_rock = band(GROUND_ROCK_BAND, d, o, w, e);
    var w_snow = band(GROUND_SNOW_BAND, d, o, w, e);

    let is_pole = pole(c, t);
    let not_pole = 1.0 - is_pole;
    w_sand = w_sand * not_pole;
    w_ground = w_ground * not_pole;
    w_rock = w_rock * not_pole;
    w_snow = w_snow + is_pole;

    var col = rock;
    col = mix(col, sand, w_sand);
    col = mix(col, forest, w_ground);
    col = mix(col, rock, w_rock);
    col = mix(col, snow, w_snow);
    return clamp(col, vec3<f32>(0.0), vec3<f32>(1.0));
}

fn linear_to_srgb(c: vec3<f32>) -> vec3<f32> {
    let lo = c * SRGB_SLOPE;
    let hi = SRGB_SCALE * pow(c, vec3<f32>(1.0 / SRGB_GAMMA)) - SRGB_OFFSET;
    return select(hi, lo, c <= vec3<f32>(SRGB_LINEAR_KNEE));
}

// The night lights' weight at untilted ground point q (elevation e, pole coordinate t), as
// `NightLights::weight` computes it on the CPU (`shells::lights`, the prelude's LIGHTS_*).
fn night_weight(q: vec3<f32>, e: f32, t: f32) -> f32 {
    let d = view.ground.z;
    let o = view.ground.x;
    let coast = sstep(o + LIGHTS_COAST.x * d, o + LIGHTS_COAST.y * d, e);
    var land = band(GROUND_FOREST_BAND, d, o, GROUND_BLEND * d, e);
    if coast == 0.0 || land == 0.0 {
        return 0.0;
    }
    land = land * (1.0 - pole(cnoise3(q), t));
    let n = normalize(q);
    let r = snoise3_grad(LIGHTS_REGION * n + view.night_regions.xyz).x;
    let region = sstep(LIGHTS_REGION_EDGES.x, LIGHTS_REGION_EDGES.y, r);
    let h = 1.0 - LIGHTS_REACH * view.night_towns.w * region;
    let towns = sstep(h, h + LIGHTS_EDGE, snoise3_grad(LIGHTS_TOWN * n + view.night_towns.xyz).x);
    return land * coast * towns;
}

// The night lights' display colour at ground point q (tilted) of shading normal n: their
// emission (linear colour times intensity times weight) on the night side only,
// smoothstep(0.1, -0.1, N.L).
fn night_glow(q: vec3<f32>, e: f32, t: f32, n: vec3<f32>) -> vec3<f32> {
    if view.night.w == 0.0 {
        return vec3<f32>(0.0);
    }
    let dark = sstep(0.1, -0.1, dot(n, light_dir(q)));
    if dark == 0.0 {
        return vec3<f32>(0.0);
    }
    let w = night_weight(untilt(q), e, t) * dark * view.night.w;
    return linear_to_srgb(min(srgb_to_linear(view.night.rgb) * w, vec3<f32>(1.0)));
}

fn gas_mix(a: vec3<f32>, b: vec3<f32>, w: f32) -> vec3<f32> {
    return a + w * (b - a);
}

// The angle the gas giant's band at latitude phi has turned by at time tau.
fn gas_drift(phi: f32, tau: f32) -> f32 {
    return view.gas.z * GAS_DRIFT * tau * cos(2.0 * view.gas.x * phi);
}

// A gas giant's colour at unit direction n (untilted) at time tau, as `GasGiant::color_at`
// computes it on the CPU (`shells::gas`, the prelude's GAS_*).
fn gas_color_at(n: vec3<f32>, tau: f32) -> vec3<f32> {
    let phi = asin(clamp(n.y, -1.0, 1.0));
    let th = -gas_drift(phi, tau);
    let s = sin(th);
    let c = cos(th);
    let x = vec3<f32>(n.x * c - n.z * s, n.y, n.x * s + n.z * c);
    let k = GAS_WARP_FREQUENCY * vec3<f32>(x.x, GAS_STRETCH * x.y, x.z) + view.gas_offset.xyz;
    let k2 = 2.0 * k + vec3<f32>(5.2, 1.3, 7.7);
    let warped = phi + view.gas.y * GAS_WARP * (snoise3_grad(k).x + 0.5 * snoise3_grad(k2).x);
    let band = cos(view.gas.x * warped);
    let profile = ((1.0 - GAS_PROFILE) + GAS_PROFILE * cos(warped)) * band * band;
    var col = gas_mix(view.gas_belt.rgb, view.gas_zone.rgb, profile);
    let lambda = atan2(n.z, n.x);
    let count = u32(view.gas_zone.w);
    for (var i = 0u; i < count; i++) {
        let st = view.storms[i];
        let centre = st.y + gas_drift(st.x, tau);
        let pi = 3.14159265358979;
        let dl = (lambda - centre + pi) - floor((lambda - centre + pi) / (2.0 * pi)) * (2.0 * pi) - pi;
        let e = dl * cos(st.x);
        let u = phi - st.x;
        let d = length(vec2<f32>(e / GAS_OVAL, u)) / st.z;
        if d < 1.0 {
            let arm = cos(GAS_ARMS * d - 2.0 * st.w * atan2(u, e));
            col = gas_mix(col, view.gas_storm.rgb, sstep(1.0, 0.3, d) * (0.7 + 0.3 * arm));
        }
    }
    return col;
}

// The gas giant's colour at untilted point q now: the loop's two windows where it has them.
fn gas_color(q: vec3<f32>) -> vec3<f32> {
    let n = normalize(q);
    let t = view.gas_time;
    let a = gas_color_at(n, t.x);
    if t.w == 0.0 {
        return a;
    }
    return (t.z * a + t.w * gas_color_at(n, t.y)) / (t.z + t.w);
}

// Ground: the per-pixel colour times ambient 0.1 plus the unclamped diffuse dot(l, n), no
// specular; the night lights added on the night side.
@fragment
fn fs_ground(v: VsOut) -> @location(0) vec4<f32> {
    let n = shading_normal(v, SHELL_GROUND);
    let m = view.materials[SHELL_GROUND];
    var col: vec3<f32>;
    if view.gas.w > 0.5 {
        col = gas_color(untilt(v.q));
    } else {
        col = ground_color(untilt(v.q), v.aux.x, v.aux.y);
    }
    let lit = dot(light_dir(v.q), n) * ring_shadow(v.q);
    let glow = night_glow(v.q, v.aux.x, v.aux.y, n);
    return output(col * (m.ambient.rgb + m.diffuse.rgb * lit) + glow, m.ambient.a);
}

// Water: blue Phong at opacity 0.6, blended additively by its pipeline.
@fragment
fn fs_water(v: VsOut) -> @location(0) vec4<f32> {
    return phong(v.q, shading_normal(v, SHELL_WATER), view.materials[SHELL_WATER]);
}

// Clouds: the mesh holds only the cloud (f >= limit, cut along the iso-line), so the
// opacity is the density wherever it is drawn.
@fragment
fn fs_clouds(v: VsOut) -> @location(0) vec4<f32> {
    return phong(v.q, shading_normal(v, SHELL_CLOUDS), view.materials[SHELL_CLOUDS]);
}

// Atmosphere: ambient in its colour, white diffuse, specular in its colour.
@fragment
fn fs_atmosphere(v: VsOut) -> @location(0) vec4<f32> {
    return phong(v.q, shading_normal(v, SHELL_ATMOSPHERE), view.materials[SHELL_ATMOSPHERE]);
}

// The rings, seen from either side: their texel's colour, lit by |N.L| where the planet
// does not shadow them, at their texel's opacity.
@fragment
fn fs_rings(v: VsOut) -> @location(0) vec4<f32> {
    let m = view.materials[SHELL_RINGS];
    let tex = ring_texel(length(v.q));
    let l = light_dir(v.q);
    let lit = abs(dot(normalize(v.normal), l)) * planet_shadow(v.q, l);
    return output(tex.rgb * (m.ambient.rgb + m.diffuse.rgb * lit), tex.a * m.ambient.a);
}

// The sun: unlit, in its diffuse colour.
@fragment
fn fs_sun(v: VsOut) -> @location(0) vec4<f32> {
    let m = view.materials[SHELL_SUN];
    return output(m.diffuse.rgb, m.ambient.a);
}

@fragment
fn fs_wire(v: VsOut) -> @location(0) vec4<f32> {
    return output(view.wire.rgb, view.wire.a);
}

// The split view's divider: a 2-pixel column at the split, drawn over everything.
@vertex
fn vs_divider(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let x0 = (view.viewport.z - 1.0 - view.viewport.x) / view.viewport.y * 2.0 - 1.0;
    let x1 = (view.viewport.z + 1.0 - view.viewport.x) / view.viewport.y * 2.0 - 1.0;
    var xs = array<f32, 6>(x0, x1, x0, x0, x1, x1);
    var ys = array<f32, 6>(-1.0, -1.0, 1.0, 1.0, -1.0, 1.0);
    return vec4<f32>(xs[i], ys[i], 0.0, 1.0);
}

@fragment
fn fs_divider() -> @location(0) vec4<f32> {
    return output(vec3<f32>(1.0, 1.0, 1.0), 1.0);
}

// The measurement pass of `planet compare`: per pixel, the shading normal (xyz) and the
// shell id (w), the interpolated position q (xyz) and the triangle number + 1 (w, exact as
// an f32 below 2^24 triangles). Drawn without an index buffer, so the triangle is
// vertex_index / 3. Two Rgba32Float targets: 32 bytes a sample, WebGPU's limit.
struct ProbeOut {
    @builtin(position) clip: vec4<f32>,
    @location(0) q: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) aux: vec2<f32>,
    @location(3) @interpolate(flat) triangle: u32,
}

struct ProbeTargets {
    @location(0) normal: vec4<f32>,
    @location(1) position: vec4<f32>,
}

@vertex
fn vs_probe(v: VsIn, @builtin(vertex_index) i: u32) -> ProbeOut {
    var out: ProbeOut;
    out.clip = view.view_proj * vec4<f32>(v.position, 1.0);
    out.q = v.position;
    out.normal = v.normal;
    out.aux = v.aux;
    out.triangle = i / 3u + 1u;
    return out;
}

@fragment
fn fs_probe(p: ProbeOut) -> ProbeTargets {
    var v: VsOut;
    v.clip = p.clip;
    v.q = p.q;
    v.normal = p.normal;
    v.aux = p.aux;
    var out: ProbeTargets;
    // aux.x is the shell's index + PROBE_SHELL_BASE (`probe::unindexed`), interpolated: rounded back.
    out.normal = vec4<f32>(shading_normal(v, u32(round(p.aux.x)) - PROBE_SHELL_BASE), p.aux.x);
    out.position = vec4<f32>(p.q, f32(p.triangle));
    return out;
}
