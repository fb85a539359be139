use little_planet::*;
use std::time::Instant;
fn main() {
    let params = Params::default();
    let base = sphere::BaseSphere::new(params.sphere, params.segments);
    for _ in 0..2 {
        let t = Instant::now();
        let _g = shells::ground(&params, &base);
        println!("ground {:?}", t.elapsed());
        let t = Instant::now();
        let _w = shells::water(&params, &base);
        println!("water {:?}", t.elapsed());
        let t = Instant::now();
        let _c = shells::clouds(&params, &base);
        println!("clouds {:?}", t.elapsed());
        let t = Instant::now();
        let p = Planet::build(&params, |_| {});
        println!("build {:?}", t.elapsed());
        let t = Instant::now();
        let glb = export::gltf::encode_glb_vec(&p, &params).unwrap();
        println!("glb {:?} {}", t.elapsed(), glb.len());
        let mut p2 = params.clone();
        p2.segments = 1024;
        let t = Instant::now();
        let base2 = sphere::BaseSphere::new(p2.sphere, 1024);
        println!("base1024 {:?}", t.elapsed());
        let t = Instant::now();
        let _g2 = shells::ground(&p2, &base2);
        println!("ground1024 {:?}", t.elapsed());
    }
}
