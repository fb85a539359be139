use std::time::Instant;
fn main() {
    for _ in 0..3 {
        let t = Instant::now();
        let s = little_planet::sphere::uv_sphere(1024, 1024);
        println!("uv {:?} {}", t.elapsed(), s.vertex_count());
        let t = Instant::now();
        drop(s);
        println!("drop {:?}", t.elapsed());
    }
}
