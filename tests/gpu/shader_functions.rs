//! The shader's own lighting functions measured on the adapter: `cos_power`, `spot_factor` and
//! `versine` of `shaders/lighting.wgsl`, run through a test-only compute entry point
//! (`shader_functions.wgsl`, appended to `lighting.wgsl`) against f64. Prints the f32 precision
//! table in docs/extremes.md (`cargo test --test gpu shader_functions -- --nocapture`).

use lightlab::gpu::{LIGHTING_WGSL, create_headless};
use lightlab::shading::versine_deg;
use wgpu::util::DeviceExt;

const ENTRY_WGSL: &str = include_str!("shader_functions.wgsl");

/// One input of `cs_functions`: `a.xyz`, exponent, `b.xyz`, 1 − cos θ of the cutoff.
#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct Case {
    a: [f32; 4],
    b: [f32; 4],
}

/// What the shader returned for one case.
#[derive(Clone, Copy, Debug)]
struct Out {
    cos_power: f32,
    spot_factor: f32,
    versine: f32,
    naive: f32,
}

fn run(cases: &[Case]) -> Vec<Out> {
    let gpu = create_headless().unwrap_or_else(|e| panic!("these tests need a GPU adapter: {e}"));
    let device = &gpu.device;
    let source = format!("{LIGHTING_WGSL}\n{ENTRY_WGSL}");
    let scope = device.push_error_scope(wgpu::ErrorFilter::Validation);
    let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some("lighting.wgsl + shader_functions.wgsl"),
        source: wgpu::ShaderSource::Wgsl(source.into()),
    });
    let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
        label: Some("cs_functions"),
        layout: None,
        module: &module,
        entry_point: Some("cs_functions"),
        compilation_options: Default::default(),
        cache: None,
    });
    if let Some(e) = pollster::block_on(scope.pop()) {
        panic!("shader_functions.wgsl: {e}");
    }
    let input = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("cases"),
        contents: bytemuck::cast_slice(cases),
        usage: wgpu::BufferUsages::STORAGE,
    });
    let size = (cases.len() * 16) as u64;
    let output = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("results"),
        size,
        usage: wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC,
        mapped_at_creation: false,
    });
    let readback = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("results readback"),
        size,
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let bind_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("cases and results"),
        layout: &pipeline.get_bind_group_layout(0),
        entries: &[
            wgpu::BindGroupEntry {
                binding: 2,
                resource: input.as_entire_binding(),
            },
            wgpu::BindGroupEntry {
                binding: 3,
                resource: output.as_entire_binding(),
            },
        ],
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    {
        let mut pass = encoder.begin_compute_pass(&Default::default());
        pass.set_pipeline(&pipeline);
        pass.set_bind_group(0, &bind_group, &[]);
        pass.dispatch_workgroups(cases.len().div_ceil(64) as u32, 1, 1);
    }
    encoder.copy_buffer_to_buffer(&output, 0, &readback, 0, size);
    gpu.queue.submit([encoder.finish()]);
    let (tx, rx) = std::sync::mpsc::channel();
    readback.map_async(wgpu::MapMode::Read, .., move |r| {
        let _ = tx.send(r);
    });
    device.poll(wgpu::PollType::wait_indefinitely()).expect("poll");
    rx.recv().expect("map callback").expect("map");
    let view = readback.get_mapped_range(..).expect("mapped range");
    let floats: &[f32] = bytemuck::cast_slice(&view);
    floats
        .chunks_exact(4)
        .map(|c| Out {
            cos_power: c[0],
            spot_factor: c[1],
            versine: c[2],
            naive: c[3],
        })
        .collect()
}

/// The f32 unit vector at angle φ from +z in the xz plane, as the GPU holds it.
fn unit(phi: f64) -> [f32; 3] {
    [phi.sin() as f32, 0.0, phi.cos() as f32]
}

fn case(a: [f32; 3], b: [f32; 3], e: f64, versin_cutoff: f64) -> Case {
    Case {
        a: [a[0], a[1], a[2], e as f32],
        b: [b[0], b[1], b[2], versin_cutoff as f32],
    }
}

/// cos^e of the angle between the f32 vectors `a` and `b` taken exactly (in f64, from the
/// angle itself: atan2(|a×b|, a·b), then exp(e·ln_1p(−2 sin²(φ/2)))), 0 where the angle is
/// 90° or more.
fn reference(a: [f32; 3], b: [f32; 3], e: f64) -> f64 {
    let a = glam::DVec3::from_array(a.map(f64::from)).normalize();
    let b = glam::DVec3::from_array(b.map(f64::from)).normalize();
    let phi = a.cross(b).length().atan2(a.dot(b));
    if phi >= std::f64::consts::FRAC_PI_2 {
        return 0.0;
    }
    let s = (0.5 * phi).sin();
    (e * (-2.0 * s * s).ln_1p()).exp()
}

#[test]
fn lobe_and_spot_factor_precision_in_f32_on_the_adapter() {
    // For each exponent, 2001 angles over the visible lobe (to where cos^e φ falls to 1e-3);
    // the spot's cutoff is 90° so every angle sampled is inside.
    let exponents = [1.0f64, 10.0, 128.0, 1e3, 1e4, 1e5, 1e6, 1e8];
    let z = [0.0f32, 0.0, 1.0];
    let mut cases = Vec::new();
    for &e in &exponents {
        let phi_max = (2.0 * 6.9 / e).sqrt().min(1.5);
        for i in 0..=2000 {
            cases.push(case(unit(phi_max * i as f64 / 2000.0), z, e, 1.0));
        }
    }
    let out = run(&cases);
    println!(
        "exponent  naive pow(a·b, e)  cos_power (lobe)  spot_factor (f_ang)   max error vs f64, 8-bit step = 0.0039"
    );
    let mut worst = 0.0f64;
    for (k, &e) in exponents.iter().enumerate() {
        let (mut naive, mut lobe, mut spot) = (0.0f64, 0.0f64, 0.0f64);
        for i in 0..=2000 {
            let j = k * 2001 + i;
            let c = &cases[j];
            let a = [c.a[0], c.a[1], c.a[2]];
            let r = reference(a, z, e);
            naive = naive.max((out[j].naive as f64 - r).abs());
            lobe = lobe.max((out[j].cos_power as f64 - r).abs());
            spot = spot.max((out[j].spot_factor as f64 - r).abs());
        }
        println!("{e:<9e} {naive:<18.6} {lobe:<17.6} {spot:.6}");
        worst = worst.max(lobe).max(spot);
        if e >= 1e6 {
            assert!(naive > 0.01, "the naive form was expected to be visibly off at e = {e}");
        }
    }
    assert!(
        worst < 1e-3,
        "the shader's lobe or spot factor is off by {worst} in f32"
    );
}

#[test]
fn spot_factor_edges_on_the_adapter() {
    let z = [0.0f32, 0.0, 1.0];
    let mut cases = Vec::new();
    let mut want = Vec::new();
    // Tiny cutoffs: inside below θ, outside above, down to 1e-6°.
    for cutoff in [1e-6f64, 1e-4, 1e-3, 0.014, 1.0, 30.0] {
        let theta = cutoff.to_radians();
        for (k, inside) in [(0.0f64, true), (0.7, true), (0.95, true), (1.05, false), (1.5, false)] {
            cases.push(case(unit(k * theta), z, 0.0, versine_deg(cutoff)));
            want.push((format!("cutoff {cutoff}° at {k}·θ"), if inside { 1.0 } else { 0.0 }));
        }
    }
    // Cutoff 90: a ray perpendicular to the axis is on the edge, inside (1 for exponent 0, 0
    // for exponent 2: cos 90° = 0).
    for (e, f) in [(0.0, 1.0), (2.0, 0.0)] {
        cases.push(case([1.0, 0.0, 0.0], [0.0, -1.0, 0.0], e, versine_deg(90.0)));
        want.push((format!("cutoff 90 edge, exponent {e}"), f));
    }
    // The light at the point (zero ray): cos φ = 0, on the edge of a 90° cone.
    cases.push(case([0.0; 3], [0.0, -1.0, 0.0], 0.0, versine_deg(90.0)));
    want.push(("light at the point, cutoff 90".into(), 1.0));
    // Textbook 180 (1 − cos θ = 2): the backward axis is inside for exponent 0 in every
    // direction, also where the f32 dot product rounds below −1; 0 for exponent 2.
    for i in 0..200 {
        let zz = 1.0 - (i as f64 + 0.5) / 100.0;
        let a = i as f64 * 2.399963229728653;
        let r = (1.0 - zz * zz).sqrt();
        let d = [(r * a.cos()) as f32, (r * a.sin()) as f32, zz as f32];
        let back = d.map(|x| -x);
        cases.push(case(back, d, 0.0, 2.0));
        want.push((format!("180 backward axis {d:?}, exponent 0"), 1.0));
        cases.push(case(back, d, 2.0, 2.0));
        want.push((format!("180 backward axis {d:?}, exponent 2"), 0.0));
    }
    // Huge exponents: exactly on the axis 1, one f32-resolvable angle off 0.
    cases.push(case(z, z, 1e30, versine_deg(10.0)));
    want.push(("exponent 1e30 on the axis".into(), 1.0));
    cases.push(case(unit(1e-3), z, 1e30, versine_deg(10.0)));
    want.push(("exponent 1e30, 1e-3 rad off".into(), 0.0));
    let out = run(&cases);
    let wrong: Vec<String> = want
        .iter()
        .zip(&out)
        .filter(|((_, w), o)| o.spot_factor as f64 != *w)
        .map(|((what, w), o)| format!("{what}: {} (want {w})", o.spot_factor))
        .collect();
    assert!(wrong.is_empty(), "{wrong:#?}");
    // The versine itself: exact at 90° and 180°, relative precision near 0.
    assert_eq!(out[cases.len() - 2].versine, 0.0);
    let small = run(&[case(unit(1e-6), z, 1.0, 1.0)])[0].versine as f64;
    assert!((small / 0.5e-12 - 1.0).abs() < 1e-5, "versine of 1e-6 rad: {small}");
}
