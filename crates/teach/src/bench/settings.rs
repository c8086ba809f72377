//! The settings a benchmark measures: which renderer, shading, mesh detail, pipeline, scale and
//! samples, the run's configuration, and the list of settings tried on a scene (its own, then
//! one knob at a time).

use serde::Serialize;

use lightlab_model::scene::{Object, Scene, Shading};

/// Which renderer a setting uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Backend {
    /// wgpu, f32.
    Gpu,
    /// The CPU reference renderer, f64 (one sample per pixel).
    Cpu,
}

/// One point in the space of speed/accuracy knobs.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Setting {
    pub backend: Backend,
    pub shading: Shading,
    /// Mesh detail for built-in shapes (`None`: the scene's own, or an OBJ).
    pub detail: Option<u32>,
    /// GPU only: the pipeline specialised to the scene (true) or the all-features one.
    pub specialised: bool,
    /// Render at `scale ×` the size, then resample to the size (2 = 2×2 supersampling).
    pub scale: f64,
    /// GPU only: samples per pixel of multisample anti-aliasing (1 = off).
    pub samples: u32,
    /// Which knob this setting varies from the scene's own setting (for the report).
    pub knob: &'static str,
}

impl Setting {
    /// The scene's own setting: the GPU, its shading and mesh, the specialised pipeline, full
    /// size, one sample per pixel.
    pub fn of_scene(scene: &Scene) -> Setting {
        Setting {
            backend: Backend::Gpu,
            shading: scene.shading,
            detail: None,
            specialised: true,
            scale: 1.0,
            samples: 1,
            knob: "scene",
        }
    }

    /// A short human-readable label, e.g. `gpu pixel d64 spec x1`.
    pub fn label(&self) -> String {
        let b = match self.backend {
            Backend::Gpu => "gpu-f32",
            Backend::Cpu => "cpu-f64",
        };
        let d = self.detail.map(|d| format!(" d{d}")).unwrap_or_default();
        let p = if self.backend == Backend::Gpu {
            if self.specialised {
                " specialised"
            } else {
                " all-features"
            }
        } else {
            ""
        };
        let m = if self.samples > 1 {
            format!(" msaa{}", self.samples)
        } else {
            String::new()
        };
        format!("{b} {}{d}{p}{m} x{}", self.shading.name(), self.scale)
    }
}

/// How a benchmark run is set up.
#[derive(Clone, Debug)]
pub struct Config {
    pub width: u32,
    pub height: u32,
    /// Frames timed per setting (after `warmup`).
    pub frames: usize,
    pub warmup: usize,
    /// Mesh details tried for built-in shapes.
    pub details: Vec<u32>,
    /// Resolution scales tried (1 is always measured).
    pub scales: Vec<f64>,
    /// MSAA sample counts tried (above 1; those the GPU lacks are skipped).
    pub msaa: Vec<u32>,
    /// Also time the CPU renderer.
    pub cpu: bool,
}

impl Default for Config {
    fn default() -> Self {
        Self {
            width: 256,
            height: 256,
            frames: 15,
            warmup: 3,
            details: vec![8, 16, 32, 64, 128, 256, 512],
            scales: vec![0.5, 2.0],
            msaa: vec![2, 4, 8],
            cpu: true,
        }
    }
}

/// The settings measured for `scene`: its own, then one knob at a time.
pub fn settings_for(scene: &Scene, cfg: &Config) -> Vec<Setting> {
    let base = Setting::of_scene(scene);
    let mut v = vec![base];
    let other = if scene.shading == Shading::Pixel {
        Shading::Vertex
    } else {
        Shading::Pixel
    };
    v.push(Setting {
        shading: other,
        knob: "shading",
        ..base
    });
    if let Object::Shape { shape, .. } = scene.object {
        let (lo, hi) = shape.detail_range();
        for &d in &cfg.details {
            if d >= lo && d <= hi {
                for sh in [Shading::Pixel, Shading::Vertex] {
                    v.push(Setting {
                        shading: sh,
                        detail: Some(d),
                        knob: "detail",
                        ..base
                    });
                }
            }
        }
    }
    v.push(Setting {
        specialised: false,
        knob: "pipeline",
        ..base
    });
    for &s in &cfg.scales {
        if s != 1.0 {
            v.push(Setting {
                scale: s,
                knob: "resolution",
                ..base
            });
        }
    }
    for &n in &cfg.msaa {
        if n > 1 {
            v.push(Setting {
                samples: n,
                knob: "multisampling",
                ..base
            });
        }
    }
    if cfg.cpu {
        v.push(Setting {
            backend: Backend::Cpu,
            knob: "backend",
            ..base
        });
    }
    v
}

/// `scene` changed to `setting`'s shading and mesh detail (the other knobs are render options,
/// not part of the scene).
pub fn apply_setting(scene: &Scene, setting: &Setting) -> Scene {
    let mut s = scene.clone();
    s.shading = setting.shading;
    if let (Some(d), Object::Shape { shape, .. }) = (setting.detail, &scene.object) {
        s.object = Object::Shape {
            shape: *shape,
            detail: d,
        };
    }
    s
}
