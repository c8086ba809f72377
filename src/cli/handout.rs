//! The lesson handout, `handout.html`: one printable page per step, self-contained (the
//! images are inline PNG data, the style is in the page; nothing comes from the network). Each
//! page holds the step's title and text, its image with one point marked, the parameters that
//! matter (model, shading, viewer, material, ambient light, every light with its attenuation),
//! the model's equation with those numbers put in at the marked point, and the try-this list.
//!
//! The marked point is the brightest pixel of the step's image (among equals, the one nearest
//! their centre); its numbers are the explorer's pixel inspector's (the same pick and the same
//! readout), so a student who clicks that pixel in the explorer sees the same equation.

use std::fmt::Write as _;

use lightlab::mesh::Mesh;
use lightlab::readout::{self, NumberFormat};
use lightlab::scene::{Scene, Shading};
use lightlab::shading::{LightKind, Model, Rgb};
use lightlab::text;

/// The marked point of a page.
pub struct Marked {
    /// The pixel (column, row) of the step's image.
    pub pixel: [u32; 2],
    /// The equation in symbols.
    pub symbolic: String,
    /// The equation with the numbers put in: one for all channels when they read the same,
    /// else one per channel; each `(label, text)`.
    pub equations: Vec<(String, String)>,
    /// The point, its normal and N·L, V·R (or N·H) of each light, as `(name, value)`.
    pub facts: Vec<(String, String)>,
    /// The shown (clamped) colour, 8-bit as the PNG stores it.
    pub rgb8: [u8; 3],
}

/// One page of the handout.
pub struct Page {
    /// `1. Why lighting?`
    pub title: String,
    /// The step's text (CommonMark, the subset the lessons use).
    pub text: String,
    /// What to try in the explorer.
    pub try_this: Vec<String>,
    /// The step's image as a PNG file's bytes, and its size in pixels.
    pub png: Vec<u8>,
    pub size: [u32; 2],
    /// The parameters that matter, as `(group, [(name, value)])`.
    pub params: Vec<(String, Vec<(String, String)>)>,
    /// The marked point, unless the image shows only background.
    pub marked: Option<Marked>,
}

/// The marked point of `scene`'s image `rgb` (tightly packed RGB8, `size` pixels): the
/// brightest covered pixel, with the inspector's readout there.
pub fn mark(scene: &Scene, mesh: &Mesh, rgb: &[u8], size: [u32; 2], format: NumberFormat) -> Option<Marked> {
    let [w, h] = size;
    let cov = lightlab::cpu::rasterize(scene, mesh, w, h);
    let covered = |i: usize| cov.fragments.get(i).is_some_and(|f| f.is_some());
    let sum = |i: usize| rgb[3 * i..3 * i + 3].iter().map(|&c| c as u32).sum::<u32>();
    let n = (w as usize * h as usize).min(rgb.len() / 3);
    let top = (0..n).filter(|&i| covered(i)).map(sum).max()?;
    // Among the brightest pixels (a flat or saturated patch has many), the one nearest their
    // centre: a point inside the patch rather than on its edge.
    let brightest: Vec<usize> = (0..n).filter(|&i| covered(i) && sum(i) == top).collect();
    let at = |i: usize| ((i % w as usize) as f64, (i / w as usize) as f64);
    let (cx, cy) = brightest
        .iter()
        .fold((0.0, 0.0), |(x, y), &i| (x + at(i).0, y + at(i).1));
    let (cx, cy) = (cx / brightest.len() as f64, cy / brightest.len() as f64);
    let d2 = |i: usize| (at(i).0 - cx).powi(2) + (at(i).1 - cy).powi(2);
    let i = *brightest.iter().min_by(|a, b| d2(**a).total_cmp(&d2(**b)))?;
    let (x, y) = ((i % w as usize) as u32, (i / w as usize) as u32);
    let pin = readout::pick(scene, mesh, w, h, x, y)?;
    let r = readout::readout(scene, &pin, format);
    let e = &r.evaluation;
    let gl = scene.model == Model::OpenGl;
    let mut facts = vec![
        ("P".to_string(), format.vec(pin.position)),
        ("N".to_string(), format.vec(e.point.normal)),
        ("V".to_string(), format.vec(e.point.view)),
    ];
    for t in &e.lights {
        let name = format!("light {}", t.index);
        facts.push((format!("{name}: N·L"), format.num(t.n_dot_l)));
        facts.push((
            format!("{name}: {}", if gl { "N·H" } else { "V·R" }),
            format.num(t.spec_cos),
        ));
        if let Some(d) = t.distance {
            facts.push((
                format!("{name}: d, f_rad"),
                format!("{}, {}", format.num(d), format.num(t.f_rad)),
            ));
        }
        if t.f_ang != 1.0 {
            facts.push((format!("{name}: f_ang"), format.num(t.f_ang)));
        }
    }
    let pxl = &rgb[i * 3..i * 3 + 3];
    Some(Marked {
        pixel: [x, y],
        symbolic: r.symbolic.clone(),
        equations: readout::equations_shown(&r),
        facts,
        rgb8: [pxl[0], pxl[1], pxl[2]],
    })
}

fn rgb(c: Rgb, format: NumberFormat) -> String {
    format!("[{}, {}, {}]", format.num(c.x), format.num(c.y), format.num(c.z))
}

/// The parameters that matter, grouped: the model, the material, the scene's ambient light
/// and each light (its kind, where it is, its colours, attenuation and cone).
pub fn params(scene: &Scene, format: NumberFormat) -> Vec<(String, Vec<(String, String)>)> {
    let gl = scene.model == Model::OpenGl;
    let p = |a: &str, b: String| (a.to_string(), b);
    let mut out = vec![(
        "Model".to_string(),
        vec![
            p(
                "model",
                if gl {
                    "OpenGL 1.x (Blinn: N·H)".into()
                } else {
                    "textbook (Phong: V·R)".into()
                },
            ),
            p(
                "shading",
                match scene.shading {
                    Shading::Pixel => "per pixel (Phong shading)".into(),
                    Shading::Vertex => "per vertex (Gouraud shading)".into(),
                    Shading::Flat => "flat (once per triangle, at its centroid)".into(),
                },
            ),
            p(
                "viewer",
                if scene.camera.local_viewer {
                    format!("local, at the eye {}", format.vec(scene.camera.eye))
                } else {
                    "infinite (V = (0, 0, 1) in eye space)".into()
                },
            ),
        ],
    )];
    let m = &scene.material;
    out.push((
        "Material".to_string(),
        vec![
            p("ke (emission)", rgb(m.emission, format)),
            p("ka (ambient)", rgb(m.ambient, format)),
            p("kd (diffuse)", rgb(m.diffuse, format)),
            p("ks (specular)", rgb(m.specular, format)),
            p(
                if gl { "s (shininess)" } else { "ns (shininess)" },
                format.num(m.shininess),
            ),
        ],
    ));
    out.push((
        "Ambient light".to_string(),
        vec![p(if gl { "global ambient" } else { "Ia" }, rgb(scene.ambient, format))],
    ));
    for (i, l) in scene.lights.iter().enumerate() {
        let mut rows = vec![
            p(
                "kind",
                format!("{}{}", l.kind.name(), if l.enabled { "" } else { " (switched off)" }),
            ),
            p(
                "fixed to",
                match l.space {
                    lightlab::shading::LightSpace::World => "the world (world coordinates)".into(),
                    lightlab::shading::LightSpace::Eye => "the eye (eye coordinates, moves with the camera)".into(),
                },
            ),
        ];
        match l.kind {
            LightKind::Directional { direction } => {
                rows.push(p("direction (w = 0)", format.vec(direction)));
            }
            LightKind::Point { position, attenuation } => {
                rows.push(p("position (w = 1)", format.vec(position)));
                rows.push(p("attenuation a0, a1, a2", rgb(Rgb::from_array(attenuation.0), format)));
            }
            LightKind::Spot {
                position,
                direction,
                cutoff,
                exponent,
                attenuation,
            } => {
                rows.push(p("position (w = 1)", format.vec(position)));
                rows.push(p("direction", format.vec(direction)));
                rows.push(p(
                    "cutoff, exponent",
                    format!("{}°, {}", format.num(cutoff), format.num(exponent)),
                ));
                rows.push(p("attenuation a0, a1, a2", rgb(Rgb::from_array(attenuation.0), format)));
            }
        }
        if gl {
            rows.push(p("ambient La", rgb(l.ambient, format)));
            rows.push(p("diffuse Ld", rgb(l.diffuse, format)));
            rows.push(p("specular Ls", rgb(l.specular, format)));
        } else {
            rows.push(p("colour Il", rgb(l.diffuse, format)));
        }
        out.push((format!("Light {i}"), rows));
    }
    out
}

/// Inline Markdown of one line: `code`, **bold** and *emphasis*, escaped.
fn inline(s: &str) -> String {
    let mut o = String::new();
    let mut rest = s;
    while let Some(i) = rest.find(['`', '*']) {
        o += &text::html(&rest[..i]);
        let tail = &rest[i..];
        let (open, tag) = if tail.starts_with('`') {
            ("`", "code")
        } else if tail.starts_with("**") {
            ("**", "strong")
        } else {
            ("*", "em")
        };
        let after = &tail[open.len()..];
        let opens = !after.starts_with(char::is_whitespace);
        match after.find(open) {
            Some(j) if j > 0 && opens => {
                let inner = &after[..j];
                let body = if tag == "code" {
                    text::html(inner)
                } else {
                    inline(inner)
                };
                let _ = write!(o, "<{tag}>{body}</{tag}>");
                rest = &after[j + open.len()..];
            }
            _ => {
                o += &text::html(open);
                rest = after;
            }
        }
    }
    o + &text::html(rest)
}

/// The lessons' Markdown as HTML: paragraphs, indented code blocks, `-`/`*` lists, `#`
/// headings (as h3) and inline code, bold and emphasis.
pub fn markdown(md: &str) -> String {
    let mut out = String::new();
    let mut para: Vec<&str> = Vec::new();
    let mut code: Vec<&str> = Vec::new();
    let mut list: Vec<String> = Vec::new();
    let flush = |out: &mut String, para: &mut Vec<&str>, code: &mut Vec<&str>, list: &mut Vec<String>| {
        if !para.is_empty() {
            let _ = writeln!(out, "<p>{}</p>", inline(&para.join(" ")));
            para.clear();
        }
        if !code.is_empty() {
            let _ = writeln!(out, "<pre>{}</pre>", text::html(&code.join("\n")));
            code.clear();
        }
        if !list.is_empty() {
            let items: String = list.iter().map(|i| format!("<li>{}</li>", inline(i))).collect();
            let _ = writeln!(out, "<ul>{items}</ul>");
            list.clear();
        }
    };
    for line in md.lines() {
        if line.trim().is_empty() {
            if code.is_empty() {
                flush(&mut out, &mut para, &mut code, &mut list);
            }
            continue;
        }
        if let Some(c) = line.strip_prefix("    ").filter(|_| para.is_empty() && list.is_empty()) {
            code.push(c);
            continue;
        }
        if !code.is_empty() {
            flush(&mut out, &mut para, &mut code, &mut list);
        }
        let t = line.trim_start();
        if let Some(item) = t.strip_prefix("- ").or_else(|| t.strip_prefix("* ")) {
            if !para.is_empty() {
                flush(&mut out, &mut para, &mut code, &mut list);
            }
            list.push(item.to_string());
        } else if let Some(h) = t.strip_prefix('#') {
            flush(&mut out, &mut para, &mut code, &mut list);
            let _ = writeln!(out, "<h3>{}</h3>", inline(h.trim_start_matches('#').trim()));
        } else if !list.is_empty() && line.starts_with("  ") {
            if let Some(last) = list.last_mut() {
                last.push(' ');
                last.push_str(t);
            }
        } else {
            if !list.is_empty() {
                flush(&mut out, &mut para, &mut code, &mut list);
            }
            para.push(t);
        }
    }
    flush(&mut out, &mut para, &mut code, &mut list);
    out
}

const STYLE: &str = r#"
:root { color-scheme: light; }
body { font-family: "DejaVu Sans", Arial, Helvetica, sans-serif; color: #111; background: #fff; margin: 0; font-size: 9.5pt; line-height: 1.3; }
header.cover { padding: 10mm 14mm 0; }
header.cover h1 { font-size: 20pt; margin: 0 0 1mm; }
header.cover p { margin: 0; }
section.step { padding: 10mm 14mm; break-before: page; page-break-before: always; }
section.step.first { break-before: auto; page-break-before: auto; }
h2 { font-size: 16pt; margin: 0 0 2.5mm; border-bottom: 2px solid #111; padding-bottom: 1mm; }
h3 { font-size: 10.5pt; margin: 2mm 0 0.8mm; }
.row { display: flex; gap: 6mm; align-items: flex-start; }
.figure { position: relative; flex: 0 0 60mm; }
.figure img { width: 60mm; height: auto; display: block; border: 1px solid #444; }
.figure svg { position: absolute; left: 0; top: 0; width: 60mm; height: 60mm; }
.figure .cap { font-size: 9pt; margin-top: 1mm; }
.text { flex: 1 1 auto; }
pre, code { font-family: "DejaVu Sans Mono", "Courier New", monospace; font-size: 9.5pt; }
pre { background: #f1f1f1; border-left: 3px solid #555; padding: 1mm 2.5mm; white-space: pre-wrap; margin: 1mm 0; }
p { margin: 1mm 0 1.5mm; }
table.params { border-collapse: collapse; font-size: 8.5pt; margin: 0; }
table.params th, table.params td { border: 1px solid #888; padding: 0.3mm 1.5mm; text-align: left; vertical-align: top; }
table.params th { background: #e6e6e6; }
.params-wrap { display: flex; flex-wrap: wrap; gap: 2mm; align-items: flex-start; }
.eq { font-family: "DejaVu Sans Mono", "Courier New", monospace; font-size: 8pt; line-height: 1.2; white-space: pre-wrap; border: 1.5px solid #111; padding: 1mm 2mm; margin: 0; }
.eqs { display: flex; flex-wrap: wrap; gap: 1.5mm; margin: 1mm 0; }
.eqs .eq { flex: 1 1 88mm; }
.swatch { display: inline-block; width: 10mm; height: 5mm; border: 1px solid #111; vertical-align: middle; }
ol.try { margin: 1mm 0; } ol.try li { margin: 0.4mm 0; }
@page { size: A4; margin: 8mm; }
@media print { section.step { padding: 1mm 3mm; } header.cover { padding: 1mm 3mm 3mm; } }
"#;

/// The handout page by page, as one HTML document.
pub fn html(title: &str, pages: &[Page]) -> String {
    let mut o = String::new();
    let _ = write!(
        o,
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>{}</title>\n<style>{STYLE}</style>\n</head>\n<body>\n",
        text::html(title)
    );
    let _ = writeln!(
        o,
        "<header class=\"cover\"><h1>{}</h1><p>{} steps · made by lightlab render --lesson · the marked point's numbers are those the explorer's pixel inspector shows there</p></header>",
        text::html(title),
        pages.len()
    );
    for (k, p) in pages.iter().enumerate() {
        let first = if k == 0 { " first" } else { "" };
        let _ = writeln!(o, "<section class=\"step{first}\" id=\"step-{}\">", k + 1);
        let _ = writeln!(o, "<h2>{}</h2>", text::html(&p.title));
        let _ = writeln!(o, "<div class=\"row\">");
        let _ = write!(
            o,
            "<div class=\"figure\"><img alt=\"{}\" src=\"data:image/png;base64,{}\">",
            text::html(&p.title),
            text::base64(&p.png)
        );
        let [w, h] = p.size;
        if let Some(m) = &p.marked {
            let (cx, cy) = (m.pixel[0] as f64 + 0.5, m.pixel[1] as f64 + 0.5);
            let r = w.max(h) as f64 * 0.03;
            let _ = write!(
                o,
                "<svg viewBox=\"0 0 {w} {h}\" preserveAspectRatio=\"none\" aria-hidden=\"true\"><circle cx=\"{cx}\" cy=\"{cy}\" r=\"{r:.1}\" fill=\"none\" stroke=\"#000\" stroke-width=\"{:.1}\"/><circle cx=\"{cx}\" cy=\"{cy}\" r=\"{r:.1}\" fill=\"none\" stroke=\"#fff\" stroke-width=\"{:.1}\" stroke-dasharray=\"{:.1}\"/></svg>",
                r * 0.35,
                r * 0.15,
                r * 0.5
            );
            let [cr, cg, cb] = m.rgb8;
            let _ = write!(
                o,
                "<div class=\"cap\">The ringed point: pixel ({}, {}) of {w}×{h}; shown as <span class=\"swatch\" style=\"background: rgb({cr}, {cg}, {cb})\"></span> ({cr}, {cg}, {cb}) in 8 bits.</div>",
                m.pixel[0], m.pixel[1]
            );
        }
        let _ = writeln!(o, "</div>");
        let _ = writeln!(o, "<div class=\"text\">{}</div>", markdown(&p.text));
        let _ = writeln!(o, "</div>");
        let _ = writeln!(o, "<h3>The parameters</h3><div class=\"params-wrap\">");
        for (group, rows) in &p.params {
            let _ = write!(
                o,
                "<table class=\"params\"><tr><th colspan=\"2\">{}</th></tr>",
                text::html(group)
            );
            for (n, v) in rows {
                let _ = write!(o, "<tr><td>{}</td><td>{}</td></tr>", text::html(n), text::html(v));
            }
            let _ = writeln!(o, "</table>");
        }
        let _ = writeln!(o, "</div>");
        if let Some(m) = &p.marked {
            let _ = writeln!(o, "<h3>The equation at the ringed point</h3>");
            let _ = writeln!(o, "<div class=\"eq\">{}</div>", text::html(&m.symbolic));
            let facts: Vec<String> = m
                .facts
                .iter()
                .map(|(n, v)| format!("{} = {}", text::html(n), text::html(v)))
                .collect();
            let _ = writeln!(o, "<p class=\"facts\">{}</p>", facts.join(" · "));
            o += "<div class=\"eqs\">";
            for (label, text) in &m.equations {
                let _ = writeln!(o, "<div class=\"eq\">{}{}</div>", text::html(label), text::html(text));
            }
            o += "</div>\n";
        }
        if !p.try_this.is_empty() {
            let _ = writeln!(o, "<h3>Try this in the explorer</h3><ol class=\"try\">");
            for t in &p.try_this {
                let _ = writeln!(o, "<li>{}</li>", inline(t));
            }
            let _ = writeln!(o, "</ol>");
        }
        let _ = writeln!(o, "</section>");
    }
    o += "</body>\n</html>\n";
    o
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn markdown_subset() {
        let h = markdown("A **bold** `N·L` <x>\nsecond line\n\n    I = ka·Ia\n\n- one\n- *two*\n");
        assert_eq!(
            h,
            "<p>A <strong>bold</strong> <code>N·L</code> &lt;x&gt; second line</p>\n<pre>I = ka·Ia</pre>\n<ul><li>one</li><li><em>two</em></li></ul>\n"
        );
        assert_eq!(inline("2 * 3 and `a*b`"), "2 * 3 and <code>a*b</code>");
    }
}
