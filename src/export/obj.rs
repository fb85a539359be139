//! Wavefront OBJ writer: one `.obj` and `.mtl` per shell, `v x y z r g b` (vertex colours
//! in the common MeshLab/Blender extension, as sRGB display values like the original's),
//! `vt`, `vn`, and `f v/vt/vn`. The MTL carries the Phong constants of the original
//! (Ka, Kd, Ks, Ns, and d for opacity).

use super::{EncodedFile, Job, RING_TEXTURE_NAMES, TEXTURE_NAMES, texture_file};
use crate::animation::{Frames, frame_name};
use crate::atomic;
use crate::color::linear_to_srgb;
use crate::material::phong;
use crate::mesh::Mesh;
use crate::params::Params;
use crate::shell::Shell;
use std::fmt::Write;

/// The OBJ set: each shell's `.obj` (an animated shell's sequence `water_0001.obj`, ...,
/// each frame built as it is written) and `.mtl`, the ground's naming the baked maps when
/// there are (`planet export` writes them beside it).
pub(crate) fn files<'a>(job: &Job<'_, 'a>) -> Vec<EncodedFile<'a>> {
    let textured = job.add.textures.is_some();
    let mut files = Vec::new();
    for (shell, mesh) in job.planet.iter().filter(|(s, _)| s.in_obj()) {
        let mtl = format!("{shell}.mtl");
        match job.add.frames.filter(|f| f.info_of(shell).is_some()) {
            Some(frames) => {
                for k in 0..frames.animation.frame_count() {
                    let name = format!("{}.obj", frame_name(shell, k));
                    let obj = ObjFrame {
                        frames,
                        shell,
                        k,
                        mtl: mtl.clone(),
                    };
                    files.push(EncodedFile::new(name, obj));
                }
            }
            None => files.push(EncodedFile::owned(
                format!("{shell}.obj"),
                obj_text(mesh, &mtl).into_bytes(),
            )),
        }
        let maps = match shell {
            Shell::Ground if textured => Some(TEXTURE_NAMES.map(texture_file)),
            Shell::Rings => Some(RING_TEXTURE_NAMES.map(texture_file)),
            _ => None,
        };
        let maps = maps.as_ref().map(|[c, n]| (c.as_str(), n.as_str()));
        files.push(EncodedFile::owned(
            mtl,
            encode_mtl_with_maps(shell, job.params, maps).into_bytes(),
        ));
    }
    files
}

/// Frame `k`'s `.obj` of an animated shell, built when written.
struct ObjFrame<'a> {
    frames: &'a Frames,
    shell: Shell,
    k: usize,
    mtl: String,
}

impl atomic::Contents for ObjFrame<'_> {
    fn write_to(&self, out: &mut dyn std::io::Write) -> std::io::Result<()> {
        let mesh = self.frames.mesh(self.shell, self.k);
        out.write_all(obj_text(&mesh, &self.mtl).as_bytes())
    }
}

/// The `.obj` text of `mesh`, its colours back to display values (the mesh holds linear
/// colours for glTF).
fn obj_text(mesh: &Mesh, mtl: &str) -> String {
    let srgb: Option<Vec<[f32; 3]>> = mesh
        .colors
        .as_ref()
        .map(|c| c.iter().map(|c| c.map(linear_to_srgb)).collect());
    encode_obj(mesh, mtl, srgb.as_deref())
}

/// The `.mtl` text for `shell`.
pub fn encode_mtl(shell: Shell, params: &Params) -> String {
    encode_mtl_with_maps(shell, params, None)
}

/// [`encode_mtl`] with texture maps: the ground's `(colour, normal)` as `map_Kd` and
/// `map_Bump` (which Blender's and tobj's OBJ readers take as the normal map), the rings'
/// `(colour, opacity)` as `map_Kd` and `map_d`.
pub fn encode_mtl_with_maps(shell: Shell, params: &Params, maps: Option<(&str, &str)>) -> String {
    let m = phong(shell, params);
    let ns = m.shininess.unwrap_or(1.0);
    let v = |c: [f32; 3]| format!("{} {} {}", c[0], c[1], c[2]);
    let mut out = format!(
        "# little-planet {} material\nnewmtl {}\nKa {}\nKd {}\nKs {}\nNs {}\nd {}\nillum 2\n",
        shell,
        shell,
        v(m.ambient),
        v(m.diffuse),
        v(m.specular),
        ns,
        m.opacity
    );
    match maps {
        Some((color, opacity)) if shell == Shell::Rings => {
            out.push_str(&format!("map_Kd {color}\nmap_d {opacity}\n"));
        }
        Some((color, normal)) => {
            out.push_str(&format!("map_Kd {color}\nmap_Bump {normal}\n"));
            // The night lights' baked emission (`bake`), at their intensity.
            if params.has_night_lights() {
                let k = params.night_lights;
                out.push_str(&format!(
                    "Ke {k} {k} {k}\nmap_Ke {}\n",
                    texture_file(crate::export::EMISSIVE_TEXTURE_NAME)
                ));
            }
        }
        None => {}
    }
    out
}

/// The `.obj` text for `mesh`, referring to `mtl_name`. `srgb_colors`: the vertex colours
/// as display values (the mesh holds them linear).
pub fn encode_obj(mesh: &Mesh, mtl_name: &str, srgb_colors: Option<&[[f32; 3]]>) -> String {
    let n = mesh.vertex_count();
    let mut s = String::with_capacity(n * 110 + mesh.indices.len() * 12);
    let _ = writeln!(
        s,
        "# little-planet {}: {} vertices, {} triangles",
        mesh.name,
        n,
        mesh.triangle_count()
    );
    let _ = writeln!(s, "mtllib {mtl_name}\no {}", mesh.name);
    for (i, p) in mesh.positions.iter().enumerate() {
        match srgb_colors {
            Some(c) => {
                let c = c[i];
                let _ = writeln!(s, "v {} {} {} {} {} {}", p[0], p[1], p[2], c[0], c[1], c[2]);
            }
            None => {
                let _ = writeln!(s, "v {} {} {}", p[0], p[1], p[2]);
            }
        }
    }
    if let Some(uv) = &mesh.texcoords {
        for t in uv.iter() {
            let _ = writeln!(s, "vt {} {}", t[0], t[1]);
        }
    }
    for v in &mesh.normals {
        let _ = writeln!(s, "vn {} {} {}", v[0], v[1], v[2]);
    }
    let _ = writeln!(s, "usemtl {}\ns 1", mesh.name);
    let has_uv = mesh.texcoords.is_some();
    for t in mesh.indices.chunks_exact(3) {
        let [a, b, c] = [t[0] + 1, t[1] + 1, t[2] + 1];
        if has_uv {
            let _ = writeln!(s, "f {a}/{a}/{a} {b}/{b}/{b} {c}/{c}/{c}");
        } else {
            let _ = writeln!(s, "f {a}//{a} {b}//{b} {c}//{c}");
        }
    }
    s
}
