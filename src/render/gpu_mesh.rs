//! Meshes on the GPU: one interleaved vertex buffer and one index buffer per shell, grown
//! as needed and rewritten in place every frame for the animated water and clouds.

use crate::mesh::Mesh;
use crate::shells::PLANET_RADIUS;
use bytemuck::{Pod, Zeroable};

/// One vertex as `planet.wgsl` reads it.
#[repr(C)]
#[derive(Clone, Copy, Debug, Default, Pod, Zeroable)]
pub(crate) struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    /// Ground: elevation `e` and pole coordinate `t`; probe meshes: the shell id.
    pub aux: [f32; 2],
}

impl Vertex {
    pub(crate) const LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<Vertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x2],
    };
}

/// The ground's per-pixel colour inputs at displaced vertex `q`: the elevation
/// `e = |q| - R` and the pole coordinate `t = 1 - acos(n.y) / pi` of its direction (the
/// UV sphere's texture `v`; the same formula on the ico sphere).
pub(crate) fn ground_aux(q: [f32; 3]) -> [f32; 2] {
    let len = (q[0] * q[0] + q[1] * q[1] + q[2] * q[2]).sqrt();
    let ny = if len > 0.0 { q[1] / len } else { 1.0 };
    [
        len - PLANET_RADIUS,
        1.0 - ny.clamp(-1.0, 1.0).acos() / std::f32::consts::PI,
    ]
}

/// The mesh's vertices, with the ground's colour inputs when `ground`.
pub(crate) fn pack(mesh: &Mesh, ground: bool) -> Vec<Vertex> {
    mesh.positions
        .iter()
        .zip(&mesh.normals)
        .map(|(&position, &normal)| Vertex {
            position,
            normal,
            aux: if ground {
                ground_aux(position)
            } else {
                [0.0; 2]
            },
        })
        .collect()
}

/// Each triangle's three edges as a line list (shared edges drawn twice; the wireframe
/// looks the same and needs no hash of edges).
pub(crate) fn edges(indices: &[u32]) -> Vec<u32> {
    let mut out = Vec::with_capacity(indices.len() * 2);
    for t in indices.chunks_exact(3) {
        out.extend_from_slice(&[t[0], t[1], t[1], t[2], t[2], t[0]]);
    }
    out
}

/// A GPU buffer that grows to fit what is written to it.
struct GrowBuffer {
    buffer: Option<wgpu::Buffer>,
    usage: wgpu::BufferUsages,
    label: &'static str,
}

impl GrowBuffer {
    fn new(label: &'static str, usage: wgpu::BufferUsages) -> Self {
        GrowBuffer {
            buffer: None,
            usage: usage | wgpu::BufferUsages::COPY_DST,
            label,
        }
    }

    fn write(&mut self, device: &wgpu::Device, queue: &wgpu::Queue, bytes: &[u8]) {
        let size = (bytes.len() as u64).max(4).next_multiple_of(4);
        if self.buffer.as_ref().is_none_or(|b| b.size() < size) {
            self.buffer = Some(device.create_buffer(&wgpu::BufferDescriptor {
                label: Some(self.label),
                size: size.next_power_of_two(),
                usage: self.usage,
                mapped_at_creation: false,
            }));
        }
        if !bytes.is_empty() {
            queue.write_buffer(self.buffer.as_ref().unwrap(), 0, bytes);
        }
    }
}

/// One shell on the GPU.
pub(crate) struct GpuMesh {
    vertices: GrowBuffer,
    indices: GrowBuffer,
    lines: GrowBuffer,
    pub index_count: u32,
    pub line_count: u32,
    /// The indices, kept to rebuild the wireframe on demand.
    triangles: Vec<u32>,
    lines_stale: bool,
}

impl GpuMesh {
    pub(crate) fn new() -> GpuMesh {
        use wgpu::BufferUsages as U;
        GpuMesh {
            vertices: GrowBuffer::new("vertices", U::VERTEX),
            indices: GrowBuffer::new("indices", U::INDEX),
            lines: GrowBuffer::new("wireframe", U::INDEX),
            index_count: 0,
            line_count: 0,
            triangles: Vec::new(),
            lines_stale: true,
        }
    }

    /// Uploads `vertices` and the triangle list `indices`.
    pub(crate) fn upload(
        &mut self,
        device: &wgpu::Device,
        queue: &wgpu::Queue,
        vertices: &[Vertex],
        indices: &[u32],
    ) {
        self.vertices
            .write(device, queue, bytemuck::cast_slice(vertices));
        self.indices
            .write(device, queue, bytemuck::cast_slice(indices));
        self.index_count = indices.len() as u32;
        self.triangles.clear();
        self.triangles.extend_from_slice(indices);
        self.lines_stale = true;
    }

    /// Makes the wireframe index buffer current (only built when the wireframe is shown).
    pub(crate) fn prepare_lines(&mut self, device: &wgpu::Device, queue: &wgpu::Queue) {
        if self.lines_stale {
            let lines = edges(&self.triangles);
            self.lines
                .write(device, queue, bytemuck::cast_slice(&lines));
            self.line_count = lines.len() as u32;
            self.lines_stale = false;
        }
    }

    pub(crate) fn vertex_buffer(&self) -> Option<&wgpu::Buffer> {
        self.vertices.buffer.as_ref()
    }
    pub(crate) fn index_buffer(&self) -> Option<&wgpu::Buffer> {
        self.indices.buffer.as_ref()
    }
    pub(crate) fn line_buffer(&self) -> Option<&wgpu::Buffer> {
        (!self.lines_stale)
            .then_some(())
            .and(self.lines.buffer.as_ref())
    }
}

impl Default for GpuMesh {
    fn default() -> Self {
        Self::new()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ground_aux_gives_elevation_and_pole_coordinate() {
        let [e, t] = ground_aux([0.0, 310.0, 0.0]);
        assert!((e - 10.0).abs() < 1e-4 && (t - 1.0).abs() < 1e-6);
        let [e, t] = ground_aux([290.0, 0.0, 0.0]);
        assert!((e + 10.0).abs() < 1e-4 && (t - 0.5).abs() < 1e-6);
        let [_, t] = ground_aux([0.0, -300.0, 0.0]);
        assert!(t.abs() < 1e-6);
    }

    #[test]
    fn edges_list_every_side_of_every_triangle() {
        assert_eq!(
            edges(&[0, 1, 2, 2, 1, 3]),
            [0, 1, 1, 2, 2, 0, 2, 1, 1, 3, 3, 2]
        );
    }
}
