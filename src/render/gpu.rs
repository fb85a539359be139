//! The wgpu device every render path shares: one instance, adapter, device and queue,
//! found headless (for `planet render` and `planet compare`), or the one eframe made for
//! the viewer's window or canvas (`planet view`, the page).

use crate::error::RenderError;

/// A wgpu device and queue with the adapter they came from.
pub struct Gpu {
    pub instance: wgpu::Instance,
    pub adapter: wgpu::Adapter,
    pub device: wgpu::Device,
    pub queue: wgpu::Queue,
}

/// What to install when no adapter is found, by platform.
#[cfg(not(target_arch = "wasm32"))]
const INSTALL_HINT: &str = if cfg!(target_os = "linux") {
    "install a Vulkan driver: your GPU's, or Mesa's software one (Debian/Ubuntu: \
     `apt-get install mesa-vulkan-drivers`)"
} else if cfg!(target_os = "macos") {
    "Metal is needed (macOS 10.13 or later)"
} else {
    "install your GPU's Vulkan or DirectX 12 driver"
};

impl Gpu {
    /// A new instance for the backends this build has (Vulkan, Metal, DX12); `WGPU_BACKEND`
    /// and the other wgpu environment variables apply.
    // The page takes eframe's instance (`of_eframe`).
    #[cfg_attr(target_arch = "wasm32", allow(dead_code))]
    pub(crate) fn instance() -> wgpu::Instance {
        let mut desc = wgpu::InstanceDescriptor::new_without_display_handle();
        desc.backends = wgpu::Backends::from_env().unwrap_or(wgpu::Backends::PRIMARY);
        desc.flags = wgpu::InstanceFlags::from_env_or_default();
        wgpu::Instance::new(desc)
    }

    #[cfg(not(target_arch = "wasm32"))]
    /// A device with no window: any adapter, hardware preferred, software (lavapipe,
    /// WARP) accepted.
    pub fn headless() -> Result<Gpu, RenderError> {
        let instance = Self::instance();
        Self::with_instance(instance, None)
    }

    #[cfg(not(target_arch = "wasm32"))]
    /// A device for `instance` that can present to `surface` when one is given.
    pub(crate) fn with_instance(
        instance: wgpu::Instance,
        surface: Option<&wgpu::Surface<'_>>,
    ) -> Result<Gpu, RenderError> {
        let adapter = pollster::block_on(instance.request_adapter(&wgpu::RequestAdapterOptions {
            power_preference: wgpu::PowerPreference::HighPerformance,
            force_fallback_adapter: false,
            compatible_surface: surface,
            apply_limit_buckets: false,
        }))
        .map_err(|e| RenderError::NoAdapter {
            reason: e.to_string(),
            hint: INSTALL_HINT,
        })?;
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("little-planet"),
            required_features: wgpu::Features::empty(),
            required_limits: Self::limits(&adapter),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        Ok(Gpu {
            instance,
            adapter,
            device,
            queue,
        })
    }

    /// The device eframe made for the viewer (its window's or its canvas's).
    pub(crate) fn of_eframe(state: &egui_wgpu::RenderState) -> Gpu {
        Gpu {
            instance: state.instance.clone(),
            adapter: state.adapter.clone(),
            device: state.device.clone(),
            queue: state.queue.clone(),
        }
    }

    /// The limits the renderer asks of `adapter`: the defaults, or WebGL2's where the
    /// backend is GL, at the adapter's resolution.
    pub(crate) fn limits(adapter: &wgpu::Adapter) -> wgpu::Limits {
        let base = if adapter.get_info().backend == wgpu::Backend::Gl {
            wgpu::Limits::downlevel_webgl2_defaults()
        } else {
            wgpu::Limits::default()
        };
        base.using_resolution(adapter.limits())
    }

    /// The adapter in words: name, backend and device type.
    pub fn describe(&self) -> String {
        let info = self.adapter.get_info();
        format!("{} ({:?}, {:?})", info.name, info.backend, info.device_type)
    }

    /// The largest MSAA sample count up to `want` that `format` supports (1 = none).
    pub fn msaa_samples(&self, format: wgpu::TextureFormat, want: u32) -> u32 {
        let flags = self.adapter.get_texture_format_features(format).flags;
        let depth = self
            .adapter
            .get_texture_format_features(super::DEPTH_FORMAT)
            .flags;
        [16, 8, 4, 2]
            .into_iter()
            .find(|&n| {
                n <= want && flags.sample_count_supported(n) && depth.sample_count_supported(n)
            })
            .unwrap_or(1)
    }

    /// Blocks until the GPU has finished all submitted work.
    pub fn wait(&self) -> Result<(), RenderError> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| RenderError::Device(e.to_string()))
    }
}
