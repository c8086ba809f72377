use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::bail;
use clap::Args;
use glam::DVec3;
use lightlab::scene::Scene;
use lightlab::shading::{Evaluation, Facing, LightKind, Model, SurfacePoint, evaluate};
use serde::Deserialize;
use serde_json::{Value, json};

#[derive(Args, Debug)]
pub struct EvalArgs {
    /// Scene file (TOML).
    pub scene: PathBuf,
    /// JSON file: `[{"position":[x,y,z],"normal":[x,y,z]}, ...]` in world space.
    pub points: PathBuf,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct PointIn {
    position: [f64; 3],
    normal: [f64; 3],
}

/// Largest points file read, bytes.
const MAX_POINTS_BYTES: u64 = 64 * 1024 * 1024;

/// Most evaluations one run makes: points × lights (a scene without lights counts as one light).
/// Each is about 0.9 KB of output; the output is written point by point as it is computed, so
/// memory does not grow with it.
pub const MAX_EVALUATIONS: u64 = 1_000_000;

/// The `samples` array, computed and written one point at a time while it is serialised.
struct Samples<'a> {
    scene: &'a Scene,
    points: &'a [PointIn],
}

impl serde::Serialize for Samples<'_> {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.collect_seq(self.points.iter().map(|p| sample(self.scene, p)))
    }
}

pub fn run(a: EvalArgs) -> anyhow::Result<ExitCode> {
    // Eye-fixed lights placed in the world: every vector reported is in world space.
    let scene = lightlab::scene::load(&a.scene)?.in_world().into_owned();
    let bytes = lightlab::files::read_bounded(&a.points, MAX_POINTS_BYTES, "points file")?;
    let text = String::from_utf8(bytes).map_err(|e| {
        anyhow::anyhow!(
            "{}: the points file is not UTF-8 text (invalid byte at offset {})",
            a.points.display(),
            e.utf8_error().valid_up_to()
        )
    })?;
    let points: Vec<PointIn> = serde_json::from_str(&text).map_err(|e| {
        anyhow::anyhow!(
            "{}:{}:{}: {} (expected [{{\"position\":[x,y,z],\"normal\":[x,y,z]}}, ...])",
            a.points.display(),
            e.line(),
            e.column(),
            lightlab::text::clip_quoted(&e.to_string())
        )
    })?;
    drop(text);
    let lights = scene.lights.len().max(1) as u64;
    let evaluations = points.len() as u64 * lights;
    if evaluations > MAX_EVALUATIONS {
        bail!(
            "{}: {} points × {lights} lights is {evaluations} evaluations; at most {MAX_EVALUATIONS} are made in one run",
            a.points.display(),
            points.len()
        );
    }
    for (i, p) in points.iter().enumerate() {
        if p.position.iter().chain(&p.normal).any(|x| !x.is_finite()) {
            bail!(
                "{}: point {i} has a coordinate that is not a finite number",
                a.points.display()
            );
        }
    }
    // The document `{"model": …, "samples": […]}`, pretty-printed, streamed to standard output.
    #[derive(serde::Serialize)]
    struct Out<'a> {
        model: &'a str,
        samples: Samples<'a>,
    }
    let out = Out {
        model: scene.model.name(),
        samples: Samples {
            scene: &scene,
            points: &points,
        },
    };
    let mut w = std::io::BufWriter::new(std::io::stdout().lock());
    serde_json::to_writer_pretty(&mut w, &out).map_err(|e| match e.io_error_kind() {
        Some(kind) => anyhow::Error::from(std::io::Error::from(kind)),
        None => anyhow::Error::from(e),
    })?;
    std::io::Write::write_all(&mut w, b"\n")?;
    std::io::Write::flush(&mut w)?;
    Ok(ExitCode::SUCCESS)
}

fn v(x: DVec3) -> Value {
    json!([x.x, x.y, x.z])
}

/// The JSON record of one evaluation (shared with tests through the CLI's output).
fn sample(scene: &Scene, p: &PointIn) -> Value {
    let position = DVec3::from_array(p.position);
    let normal = DVec3::from_array(p.normal);
    // Facing from the geometry: the side of the surface the eye is on.
    let facing = if normal.dot(scene.camera.eye - position) >= 0.0 {
        Facing::Front
    } else {
        Facing::Back
    };
    let e: Evaluation = evaluate(
        &scene.lighting(),
        &scene.material,
        &SurfacePoint {
            position,
            normal,
            facing,
        },
        &scene.viewer(),
    );
    let spec_key = if scene.model == Model::OpenGl {
        "n_dot_h"
    } else {
        "v_dot_r"
    };
    let lights: Vec<Value> = e
        .lights
        .iter()
        .map(|t| {
            let kind = scene.lights[t.index].kind;
            let mut o = json!({
                "index": t.index,
                "type": kind.name(),
                "L": v(t.l),
                "n_dot_l": t.n_dot_l,
                spec_key: t.spec_cos,
                if scene.model == Model::OpenGl { "H" } else { "R" }: v(t.r_or_h),
                "f_rad": t.f_rad,
                "f_ang": t.f_ang,
                "ambient": v(t.ambient),
                "diffuse": v(t.diffuse),
                "specular": v(t.specular),
            });
            if let Some(d) = t.distance {
                o["distance"] = json!(d);
            }
            if let (LightKind::Spot { .. }, Some(c)) = (kind, t.spot_cos) {
                o["cos_phi"] = json!(c);
            }
            o
        })
        .collect();
    let pt = &e.point;
    json!({
        "position": p.position,
        "normal": p.normal,
        "facing": if facing == Facing::Front { "front" } else { "back" },
        "color": v(pt.color),
        "unclamped": v(pt.unclamped),
        "terms": {
            "N": v(pt.normal),
            "V": v(pt.view),
            "emission": v(pt.emission),
            "ambient": v(pt.ambient),
            "diffuse": v(pt.diffuse),
            "specular": v(pt.specular),
            "lights": lights,
        }
    })
}
