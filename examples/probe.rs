use little_planet::*;
use std::time::Instant;
fn main() {
    let params = Params::default();
    let t = Instant::now();
    let base = sphere::BaseSphere::new(params.sphere, params.segments);
    println!("base {:?}", t.elapsed());
    let t = Instant::now();
    let g = shells::ground(&params, &base);
    println!("ground {:?}", t.elapsed());
    let t = Instant::now();
    let _w = shells::water(&params, &base);
    println!("water {:?}", t.elapsed());
    let t = Instant::now();
    let _c = shells::clouds(&params, &base);
    println!("clouds {:?}", t.elapsed());
    let t = Instant::now();
    let _a = shells::atmosphere(&params, &base);
    println!("atm {:?}", t.elapsed());
    let t = Instant::now();
    let p = Planet::build(&params, |_| {});
    println!("build {:?}", t.elapsed());
    let t = Instant::now();
    let glb = export::gltf::encode_glb(&p, &params).unwrap();
    println!("glb {:?} {}", t.elapsed(), glb.len());
    let t = Instant::now();
    std::fs::write("/tmp/x.glb", &glb).unwrap();
    println!("write {:?}", t.elapsed());
    let mut p2 = params.clone();
    p2.segments = 1024;
    let base = sphere::BaseSphere::new(p2.sphere, 1024);
    let t = Instant::now();
    let g2 = shells::ground(&p2, &base);
    println!("ground1024 {:?}", t.elapsed());
    let t = Instant::now();
    let n: f32 = (0..1_000_000)
        .map(|i| noise::snoise3([i as f32 * 0.001, 1.3, 2.7]))
        .sum();
    println!("snoise3 {:?}/M {n}", t.elapsed());
    let t = Instant::now();
    let n: f32 = (0..1_000_000)
        .map(|i| noise::snoise3_grad([i as f32 * 0.001, 1.3, 2.7]).0)
        .sum();
    println!("snoise3_grad {:?}/M {n}", t.elapsed());
    let t = Instant::now();
    let n: f32 = (0..1_000_000)
        .map(|i| noise::snoise4_grad([i as f32 * 0.001, 1.3, 2.7, 0.5]).0)
        .sum();
    println!("snoise4_grad {:?}/M {n}", t.elapsed());
    let t = Instant::now();
    let n: f32 = (0..1_000_000)
        .map(|i| noise::cnoise3([i as f32 * 0.001, 1.3, 2.7]))
        .sum();
    println!("cnoise3 {:?}/M {n}", t.elapsed());
    drop((g, g2));
}
