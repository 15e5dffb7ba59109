//! Adapter and device: a hardware adapter when there is one, else a software one
//! (Mesa's lavapipe). `WGPU_BACKEND` and `WGPU_ADAPTER_NAME` are honoured.

use super::RenderError;
use std::sync::{Arc, Mutex};

/// A wgpu error on one line: its message and the first cause, if any.
#[must_use]
pub fn one_line(e: &wgpu::Error) -> String {
    let mut text = e
        .to_string()
        .lines()
        .map(|l| l.trim().trim_end_matches(':'))
        .filter(|l| !l.is_empty() && *l != "Caused by")
        .collect::<Vec<_>>()
        .join(": ");
    if text.len() > 300 {
        text.truncate(text.floor_char_boundary(300));
    }
    text
}

/// A device and queue on a chosen adapter.
pub struct Gpu {
    /// The wgpu instance.
    pub instance: wgpu::Instance,
    /// The adapter in use.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
}

fn rank(info: &wgpu::AdapterInfo) -> (u8, u8) {
    let kind = match info.device_type {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Cpu => 3,
        wgpu::DeviceType::Other => 4,
    };
    let backend = match info.backend {
        wgpu::Backend::Vulkan | wgpu::Backend::Metal | wgpu::Backend::Dx12 => 0,
        _ => 1,
    };
    (kind, backend)
}

/// What the renderer needs that not every adapter has: the circles' records are a
/// storage buffer read by the vertex shader (WebGL2-class GL has none). `None` when
/// `adapter` has it, else what is missing.
#[must_use]
pub fn lacks(adapter: &wgpu::Adapter) -> Option<&'static str> {
    let vertex_storage = adapter.get_downlevel_capabilities().flags.contains(wgpu::DownlevelFlags::VERTEX_STORAGE);
    let limits = adapter.limits();
    if !vertex_storage || limits.max_storage_buffers_per_shader_stage < 1 || limits.max_storage_buffer_binding_size == 0
    {
        Some("storage buffers in vertex shaders")
    } else {
        None
    }
}

/// The limits the renderer asks of a device on `adapter`: wgpu's downlevel defaults
/// (which include storage buffers) with the adapter's own texture sizes.
#[must_use]
pub fn required_limits(adapter: &wgpu::Adapter) -> wgpu::Limits {
    wgpu::Limits::downlevel_defaults().using_resolution(adapter.limits())
}

/// The backends `WGPU_BACKEND` asks for (`None` when it is unset), or the error
/// when it names none wgpu knows.
pub fn backends_from_env() -> Result<Option<wgpu::Backends>, RenderError> {
    match (wgpu::Backends::from_env(), std::env::var("WGPU_BACKEND")) {
        (Some(b), Ok(v)) if b.is_empty() => Err(RenderError::NoBackend(v, "names no backend wgpu knows")),
        (b, _) => Ok(b),
    }
}

/// The preferred adapter: a hardware one before a software one, native APIs before
/// GL, among those whose name contains `WGPU_ADAPTER_NAME` (case-insensitive) when
/// it is set and that have what the renderer needs ([`lacks`]).
pub fn choose(adapters: Vec<wgpu::Adapter>) -> Result<wgpu::Adapter, RenderError> {
    if adapters.is_empty() {
        return Err(RenderError::NoAdapter);
    }
    let wanted = std::env::var("WGPU_ADAPTER_NAME").ok().map(|s| s.to_lowercase());
    let named: Vec<wgpu::Adapter> = match &wanted {
        Some(name) => adapters.into_iter().filter(|a| a.get_info().name.to_lowercase().contains(name)).collect(),
        None => adapters,
    };
    if named.is_empty() {
        return Err(RenderError::NoMatchingAdapter(wanted.unwrap_or_default()));
    }
    let (mut candidates, lacking): (Vec<wgpu::Adapter>, Vec<wgpu::Adapter>) =
        named.into_iter().partition(|a| lacks(a).is_none());
    if candidates.is_empty()
        && let Some(first) = lacking.first()
    {
        return Err(RenderError::Unsupported {
            adapter: describe(&first.get_info()),
            lacks: lacks(first).unwrap_or_default(),
        });
    }
    candidates.sort_by_key(|a| rank(&a.get_info()));
    Ok(candidates.remove(0))
}

/// One line describing an adapter.
#[must_use]
pub fn describe(info: &wgpu::AdapterInfo) -> String {
    format!("{} ({:?}, {:?}, driver {} {})", info.name, info.backend, info.device_type, info.driver, info.driver_info)
}

impl Gpu {
    /// Picks an adapter and opens a device. With `verbose`, says which on stderr.
    pub fn new(verbose: bool) -> Result<Self, RenderError> {
        Self::on(backends_from_env()?, verbose).map_err(|e| match (e, std::env::var("WGPU_BACKEND")) {
            // (none among the backends WGPU_BACKEND names: said of it)
            (RenderError::NoAdapter, Ok(v)) => RenderError::NoBackend(v, "has no adapter on this machine"),
            (e, _) => e,
        })
    }

    /// As [`Gpu::new`], among the adapters of `backends` (`None`: what `new` tries
    /// without `WGPU_BACKEND`, the native APIs and then GL).
    pub fn on(backends: Option<wgpu::Backends>, verbose: bool) -> Result<Self, RenderError> {
        // Without WGPU_BACKEND, try the native APIs first and GL only if they have
        // nothing (probing GL without a display prints driver noise).
        let open = |backends: wgpu::Backends| {
            let mut desc = wgpu::InstanceDescriptor::new_without_display_handle_from_env();
            desc.backends = backends;
            let instance = wgpu::Instance::new(desc);
            let adapters = pollster::block_on(instance.enumerate_adapters(backends));
            (instance, adapters)
        };
        let (instance, adapters) = match backends {
            Some(b) => open(b),
            None => {
                let native = open(wgpu::Backends::PRIMARY);
                if native.1.is_empty() { open(wgpu::Backends::GL) } else { native }
            }
        };
        let adapter = choose(adapters)?;
        if verbose {
            crate::say!("adapter: {}", describe(&adapter.get_info()));
        }
        let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
            label: Some("versor"),
            required_features: wgpu::Features::empty(),
            required_limits: required_limits(&adapter),
            experimental_features: wgpu::ExperimentalFeatures::disabled(),
            memory_hints: wgpu::MemoryHints::Performance,
            trace: wgpu::Trace::Off,
        }))
        .map_err(|e| RenderError::Device(e.to_string()))?;
        Ok(Self { instance, adapter, device, queue })
    }

    /// From now on, keeps the device's first uncaught error in the slot it returns
    /// instead of panicking (wgpu's default). For the command line, which turns it
    /// into one line and exit code 2; tests keep the panic, so that a validation
    /// error fails them.
    pub fn capture_errors(&self) -> Arc<Mutex<Option<String>>> {
        let slot = Arc::new(Mutex::new(None));
        let sink = Arc::clone(&slot);
        self.device.on_uncaptured_error(Arc::new(move |e: wgpu::Error| {
            if let Ok(mut first) = sink.lock()
                && first.is_none()
            {
                *first = Some(one_line(&e));
            }
        }));
        slot
    }

    /// The largest texture side this device accepts.
    #[must_use]
    pub fn max_texture_side(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }
}
