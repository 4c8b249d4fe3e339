//! Adapter listing and selection, device creation, error capture.
//!
//! Any adapter wgpu can open works: real GPUs (Vulkan, Metal, DX12, GL) and
//! the Mesa software rasterisers lavapipe (Vulkan) and llvmpipe (GL), which
//! run headless with no environment variables. `WGPU_BACKEND` (e.g.
//! `vulkan`, `gl`) restricts the backends as in every wgpu program.

use crate::error::RenderError;
use std::sync::{Arc, Mutex};

/// Which adapter to open.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub enum AdapterChoice {
    /// The best one: discrete GPU, then integrated, virtual, other, CPU;
    /// Vulkan/Metal/DX12 before GL among equals.
    #[default]
    Auto,
    /// The adapter at this index of [`list_adapters`].
    Index(usize),
    /// The first adapter whose name (or backend name) contains this,
    /// case-insensitively.
    Name(String),
}

impl AdapterChoice {
    /// Parses `--adapter`: a number is an index, anything else a name
    /// substring; `auto` or an empty string is [`AdapterChoice::Auto`].
    pub fn parse(s: &str) -> AdapterChoice {
        let s = s.trim();
        if s.is_empty() || s.eq_ignore_ascii_case("auto") {
            AdapterChoice::Auto
        } else if let Ok(i) = s.parse::<usize>() {
            AdapterChoice::Index(i)
        } else {
            AdapterChoice::Name(s.to_string())
        }
    }
}

/// A printable description of one adapter.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct AdapterSummary {
    /// Position in the enumeration order (what an index choice refers to).
    pub index: usize,
    /// The adapter's name as the driver reports it.
    pub name: String,
    /// `Vulkan`, `Gl`, `Metal`, `Dx12`.
    pub backend: String,
    /// `DiscreteGpu`, `IntegratedGpu`, `VirtualGpu`, `Cpu`, `Other`.
    pub device_type: String,
    /// Driver name and version, empty when the driver gives none.
    pub driver: String,
}

impl std::fmt::Display for AdapterSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}: {} [{}, {}]",
            self.index, self.name, self.backend, self.device_type
        )?;
        if !self.driver.is_empty() {
            write!(f, " ({})", self.driver)?;
        }
        Ok(())
    }
}

/// Options for opening a GPU.
#[derive(Clone, Debug, Default)]
pub struct GpuOptions {
    /// Which adapter to open.
    pub adapter: AdapterChoice,
    /// Backends to consider; `None` = `WGPU_BACKEND` or all. `Some(empty)`
    /// finds no adapter (used to test that path).
    pub backends: Option<wgpu::Backends>,
}

fn instance(backends: Option<wgpu::Backends>) -> wgpu::Instance {
    let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
    if let Some(b) = backends {
        desc.backends = b;
    }
    wgpu::Instance::new(desc)
}

fn summary(index: usize, a: &wgpu::Adapter) -> AdapterSummary {
    let info = a.get_info();
    let driver = [info.driver.as_str(), info.driver_info.as_str()]
        .iter()
        .filter(|s| !s.is_empty())
        .copied()
        .collect::<Vec<_>>()
        .join(" ");
    AdapterSummary {
        index,
        name: info.name.clone(),
        backend: format!("{:?}", info.backend),
        device_type: format!("{:?}", info.device_type),
        driver,
    }
}

fn enumerate(backends: Option<wgpu::Backends>) -> Vec<wgpu::Adapter> {
    let inst = instance(backends);
    let b = backends.unwrap_or_else(|| wgpu::Backends::from_env().unwrap_or(wgpu::Backends::all()));
    pollster::block_on(inst.enumerate_adapters(b))
}

/// Every adapter wgpu can see, in a stable order (the index is what
/// [`AdapterChoice::Index`] takes).
pub fn list_adapters() -> Vec<AdapterSummary> {
    list_adapters_with(None)
}

/// [`list_adapters`] restricted to some backends.
pub fn list_adapters_with(backends: Option<wgpu::Backends>) -> Vec<AdapterSummary> {
    enumerate(backends)
        .iter()
        .enumerate()
        .map(|(i, a)| summary(i, a))
        .collect()
}

fn rank(a: &wgpu::Adapter) -> (u8, u8) {
    let info = a.get_info();
    let t = match info.device_type {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Other => 3,
        wgpu::DeviceType::Cpu => 4,
    };
    let b = match info.backend {
        wgpu::Backend::Vulkan | wgpu::Backend::Metal | wgpu::Backend::Dx12 => 0,
        wgpu::Backend::Gl => 1,
        _ => 2,
    };
    (t, b)
}

/// An open device: adapter, device, queue, and the errors wgpu reported.
pub struct Gpu {
    /// The adapter the device was opened on.
    pub adapter: wgpu::Adapter,
    /// The device; its uncaptured errors are collected, not panicked on.
    pub device: wgpu::Device,
    /// The device's queue.
    pub queue: wgpu::Queue,
    /// The adapter's description, for outputs.
    pub info: AdapterSummary,
    errors: Arc<Mutex<Vec<String>>>,
}

impl std::fmt::Debug for Gpu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Gpu")
            .field("info", &self.info)
            .finish_non_exhaustive()
    }
}

impl Gpu {
    /// Opens the adapter `opts` asks for. With [`AdapterChoice::Auto`] the
    /// candidates are tried best first until one gives a device.
    ///
    /// # Errors
    /// [`RenderError::NoAdapter`] when wgpu lists none;
    /// [`RenderError::AdapterNotFound`] when the index or name asked for
    /// matches none; [`RenderError::Device`] when no candidate gives a
    /// device (the last reason is kept).
    pub fn new(opts: &GpuOptions) -> Result<Gpu, RenderError> {
        let adapters = enumerate(opts.backends);
        if adapters.is_empty() {
            return Err(RenderError::NoAdapter);
        }
        let names = || {
            adapters
                .iter()
                .enumerate()
                .map(|(i, a)| summary(i, a).to_string())
                .collect()
        };
        let order: Vec<usize> = match &opts.adapter {
            AdapterChoice::Auto => {
                let mut v: Vec<usize> = (0..adapters.len()).collect();
                v.sort_by_key(|&i| rank(&adapters[i]));
                v
            }
            AdapterChoice::Index(i) => {
                if *i >= adapters.len() {
                    return Err(RenderError::AdapterNotFound {
                        wanted: i.to_string(),
                        available: names(),
                    });
                }
                vec![*i]
            }
            AdapterChoice::Name(n) => {
                let n = n.to_lowercase();
                let hit = adapters.iter().position(|a| {
                    let s = summary(0, a);
                    s.name.to_lowercase().contains(&n) || s.backend.to_lowercase() == n
                });
                match hit {
                    Some(i) => vec![i],
                    None => {
                        return Err(RenderError::AdapterNotFound {
                            wanted: n,
                            available: names(),
                        })
                    }
                }
            }
        };
        let mut last_err = String::new();
        for i in order {
            match open(&adapters[i]) {
                Ok((device, queue)) => {
                    let errors = Arc::new(Mutex::new(Vec::new()));
                    let sink = errors.clone();
                    // The default handler panics; collect errors instead and
                    // report them from the call that caused them.
                    device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
                        if let Ok(mut v) = sink.lock() {
                            v.push(e.to_string());
                        }
                    }));
                    return Ok(Gpu {
                        adapter: adapters[i].clone(),
                        device,
                        queue,
                        info: summary(i, &adapters[i]),
                        errors,
                    });
                }
                Err(e) => last_err = format!("{}: {e}", summary(i, &adapters[i])),
            }
        }
        Err(RenderError::Device(last_err))
    }

    /// Returns (and clears) the errors wgpu reported since the last call.
    pub(crate) fn take_errors(&self) -> Result<(), RenderError> {
        let mut v = self
            .errors
            .lock()
            .map_err(|_| RenderError::Gpu("error log poisoned".into()))?;
        if v.is_empty() {
            Ok(())
        } else {
            let msg = v.join("; ");
            v.clear();
            Err(RenderError::Gpu(msg))
        }
    }

    /// Whether `format` can be rendered with `samples` samples per pixel.
    pub fn supports_samples(&self, format: wgpu::TextureFormat, samples: u32) -> bool {
        self.adapter
            .get_texture_format_features(format)
            .flags
            .sample_count_supported(samples)
    }

    /// Blocks until the queue is idle.
    pub(crate) fn wait(&self) -> Result<(), RenderError> {
        self.device
            .poll(wgpu::PollType::wait_indefinitely())
            .map(|_| ())
            .map_err(|e| RenderError::Gpu(e.to_string()))
    }
}

fn open(adapter: &wgpu::Adapter) -> Result<(wgpu::Device, wgpu::Queue), String> {
    let desc = wgpu::DeviceDescriptor {
        label: Some("sh9-render"),
        // Timestamp queries where the adapter has them (benchmarks time the
        // projection pass with them; nothing else needs a feature).
        required_features: adapter.features() & wgpu::Features::TIMESTAMP_QUERY,
        // Everything the adapter offers, so large images and textures work
        // on every adapter that can hold them.
        required_limits: adapter.limits(),
        ..Default::default()
    };
    pollster::block_on(adapter.request_device(&desc)).map_err(|e| e.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parse_choice() {
        assert_eq!(AdapterChoice::parse("2"), AdapterChoice::Index(2));
        assert_eq!(
            AdapterChoice::parse("llvm"),
            AdapterChoice::Name("llvm".into())
        );
        assert_eq!(AdapterChoice::parse("auto"), AdapterChoice::Auto);
    }

    #[test]
    fn no_backends_no_adapter() {
        let opts = GpuOptions {
            adapter: AdapterChoice::Auto,
            backends: Some(wgpu::Backends::empty()),
        };
        let err = Gpu::new(&opts).unwrap_err();
        assert!(matches!(err, RenderError::NoAdapter), "{err}");
        assert!(err.to_string().contains("mesa-vulkan-drivers"), "{err}");
    }
}
