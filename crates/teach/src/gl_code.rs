//! The scene as OpenGL 1.x code, in the order a GL program makes its calls: the projection,
//! an identity modelview, the lights fixed to the eye (their `GL_POSITION` and
//! `GL_SPOT_DIRECTION` are taken through that identity), `gluLookAt`, the lights fixed to the
//! world, then the material and the light model. The command view draws these lines with
//! every number draggable; `lightlab code SCENE.toml` prints them as C ([`to_c`]).

use lightlab_model::fields::Cell;
use lightlab_model::scene::{Scene, Shading};
use lightlab_model::shading::{LightKind, LightSpace, SpecularNormalisation, specular_factor};

/// How a piece of the listing is coloured.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Style {
    /// Declarations and arguments.
    Code,
    /// GL calls.
    Keyword,
    /// Comments.
    Comment,
    /// A switched-off light's lines.
    Dim,
}

/// One piece of a line: text, or a cell of the scene (drawn as [`Cell::display`]).
#[derive(Clone, Debug, PartialEq)]
pub enum Piece {
    /// Fixed text.
    Text(String, Style),
    /// A cell: an editable number.
    Cell(Cell),
    /// The fixed alpha `1.00` of a colour (not editable).
    Alpha,
    /// The link switch of the colour whose red channel this is (nothing in the C text).
    Link(Cell),
}

/// One line of the listing; an empty line is a gap.
pub type Line = Vec<Piece>;

/// A cell of a vector or colour, by channel.
type Channel = fn(usize) -> Cell;
/// A light's cell, by light and channel.
type LightChannel = fn(usize, usize) -> Cell;

/// The listing being written, line by line.
struct Listing {
    lines: Vec<Line>,
}

impl Listing {
    fn line(&mut self, pieces: Line) {
        self.lines.push(pieces);
    }
    fn text(&mut self, s: &str, style: Style) {
        self.lines.push(vec![Piece::Text(s.into(), style)]);
    }
    fn gap(&mut self) {
        self.lines.push(Vec::new());
    }
}

/// A piece of fixed text.
fn plain(s: impl Into<String>, style: Style) -> Piece {
    Piece::Text(s.into(), style)
}

/// `{ a, b, c, d };` with `f(0..3)` editable and `alpha` editable or the fixed 1.
fn vec4(pieces: &mut Line, f: impl Fn(usize) -> Cell, alpha: Option<Cell>) {
    pieces.push(plain("{ ", Style::Code));
    for i in 0..3 {
        pieces.push(Piece::Cell(f(i)));
        pieces.push(plain(", ", Style::Code));
    }
    pieces.push(alpha.map(Piece::Cell).unwrap_or(Piece::Alpha));
    pieces.push(plain(" };", Style::Code));
    if f(0).rgb_group().is_some() {
        pieces.push(Piece::Link(f(0)));
    }
}

/// A call `name(args…);` whose arguments are text.
fn call(out: &mut Listing, name: &str, args: &str, style: Style) {
    out.line(vec![plain(name, Style::Keyword), plain(format!("({args});"), style)]);
}

/// A call `name(prefix, <number>);`.
fn call_num(out: &mut Listing, name: &str, prefix: &str, cell: Cell, style: Style) {
    out.line(vec![
        plain(name, Style::Keyword),
        plain(format!("({prefix}, "), style),
        Piece::Cell(cell),
        plain(");", style),
    ]);
}

/// Light `l`'s declarations and calls.
fn light_block(out: &mut Listing, scene: &Scene, l: usize) {
    let Some(light) = scene.lights.get(l) else { return };
    let dim = if light.enabled { Style::Code } else { Style::Dim };
    let gl = format!("GL_LIGHT{l}");
    let fixed = match light.space {
        LightSpace::World => "fixed to the world",
        LightSpace::Eye => "fixed to the eye",
    };
    out.text(
        &format!("/* light {l}: {}, {fixed} */", light.kind.name()),
        Style::Comment,
    );
    let arrays: [(&str, LightChannel, bool); 4] = [
        ("pos", Cell::LightPos, true),
        ("Ka", Cell::LightAmbient, false),
        ("Kd", Cell::LightDiffuse, false),
        ("Ks", Cell::LightSpecular, false),
    ];
    for (arr, f, w) in arrays {
        let mut pieces = vec![plain(
            format!("GLfloat light{l}_{arr}[]{} = ", if arr == "pos" { "" } else { " " }),
            dim,
        )];
        vec4(&mut pieces, |i| f(l, i), w.then_some(f(l, 3)));
        out.line(pieces);
    }
    for (what, arr) in [
        ("GL_POSITION", "pos"),
        ("GL_AMBIENT", "Ka"),
        ("GL_DIFFUSE", "Kd"),
        ("GL_SPECULAR", "Ks"),
    ] {
        call(out, "glLightfv", &format!("{gl}, {what}, light{l}_{arr}"), dim);
    }
    if light.kind.position().is_some() {
        if matches!(light.kind, LightKind::Spot { .. }) {
            let mut pieces = vec![plain(format!("GLfloat spot{l}_dir[]   = {{ "), dim)];
            for i in 0..3 {
                pieces.push(Piece::Cell(Cell::SpotDir(l, i)));
                pieces.push(plain(if i < 2 { ", " } else { " };" }, Style::Code));
            }
            out.line(pieces);
            call(out, "glLightfv", &format!("{gl}, GL_SPOT_DIRECTION, spot{l}_dir"), dim);
            call_num(
                out,
                "glLightf",
                &format!("{gl}, GL_SPOT_EXPONENT"),
                Cell::SpotExponent(l),
                dim,
            );
        }
        call_num(
            out,
            "glLightf",
            &format!("{gl}, GL_SPOT_CUTOFF"),
            Cell::SpotCutoff(l),
            dim,
        );
        for (k, name) in [
            "GL_CONSTANT_ATTENUATION",
            "GL_LINEAR_ATTENUATION",
            "GL_QUADRATIC_ATTENUATION",
        ]
        .iter()
        .enumerate()
        {
            call_num(out, "glLightf", &format!("{gl}, {name}"), Cell::Atten(l, k), dim);
        }
    }
    let enable = if light.enabled { "glEnable" } else { "glDisable" };
    out.line(vec![plain(format!("{enable}({gl});"), Style::Keyword)]);
    out.gap();
}

/// The scene's OpenGL listing, line by line (see the module's documentation for the order).
pub fn lines(scene: &Scene) -> Vec<Line> {
    let mut out = Listing { lines: Vec::new() };
    camera_and_lights(&mut out, scene);
    material(&mut out, scene);
    light_model(&mut out, scene);
    out.text("glEnable(GL_LIGHTING);", Style::Keyword);
    out.lines
}

/// The projection, the modelview matrix with `gluLookAt`, and each light on its side of it
/// (fixed to the eye before, fixed to the world after).
fn camera_and_lights(o: &mut Listing, scene: &Scene) {
    o.text("/* projection */", Style::Comment);
    o.text("glMatrixMode(GL_PROJECTION);", Style::Keyword);
    o.text("glLoadIdentity();", Style::Keyword);
    o.line(vec![
        plain("gluPerspective(", Style::Keyword),
        Piece::Cell(Cell::Fov),
        plain(", aspect, zNear, zFar);", Style::Code),
    ]);
    o.gap();
    o.text(
        "/* modelview: the eye at the origin, looking down -z */",
        Style::Comment,
    );
    o.text("glMatrixMode(GL_MODELVIEW);", Style::Keyword);
    o.text("glLoadIdentity();", Style::Keyword);
    o.gap();
    let in_space = |space: LightSpace| (0..scene.lights.len()).filter(move |&l| scene.lights[l].space == space);
    if in_space(LightSpace::Eye).next().is_some() {
        o.text(
            "/* lights fixed to the eye: set before gluLookAt, in eye coordinates */",
            Style::Comment,
        );
        for l in in_space(LightSpace::Eye) {
            light_block(o, scene, l);
        }
    }
    let look: [(&str, Channel, &str); 3] = [
        ("gluLookAt(", Cell::Eye, ",   /* eye */"),
        ("          ", Cell::Target, ",   /* center */"),
        ("          ", Cell::Up, ");  /* up */"),
    ];
    for (lead, f, tail) in look {
        let mut pieces = vec![plain(lead, Style::Keyword)];
        for i in 0..3 {
            pieces.push(Piece::Cell(f(i)));
            if i < 2 {
                pieces.push(plain(", ", Style::Code));
            }
        }
        pieces.push(plain(tail, Style::Code));
        o.line(pieces);
    }
    o.gap();
    if in_space(LightSpace::World).next().is_some() {
        o.text(
            "/* lights fixed to the world: set after gluLookAt, in world coordinates */",
            Style::Comment,
        );
        for l in in_space(LightSpace::World) {
            light_block(o, scene, l);
        }
    }
}

/// The material's arrays and calls, and the energy factor's note where it applies.
fn material(o: &mut Listing, scene: &Scene) {
    o.text("/* material */", Style::Comment);
    let mats: [(&str, &str, Channel); 4] = [
        ("Ka", "GL_AMBIENT", Cell::MatAmbient),
        ("Kd", "GL_DIFFUSE", Cell::MatDiffuse),
        ("Ks", "GL_SPECULAR", Cell::MatSpecular),
        ("Ke", "GL_EMISSION", Cell::MatEmission),
    ];
    for (arr, _, f) in mats {
        let mut pieces = vec![plain(format!("GLfloat material_{arr}[] = "), Style::Code)];
        vec4(&mut pieces, f, None);
        o.line(pieces);
    }
    o.line(vec![
        plain("GLfloat material_Se = ", Style::Code),
        Piece::Cell(Cell::Shininess),
        plain(";", Style::Code),
    ]);
    let face = if scene.two_sided {
        "GL_FRONT_AND_BACK"
    } else {
        "GL_FRONT"
    };
    for (arr, what, _) in mats {
        call(
            o,
            "glMaterialfv",
            &format!("{face}, {what}, material_{arr}"),
            Style::Code,
        );
    }
    call(
        o,
        "glMaterialf",
        &format!("{face}, GL_SHININESS, material_Se"),
        Style::Code,
    );
    if scene.specular_normalisation == SpecularNormalisation::Energy {
        let factor = specular_factor(scene.model, scene.specular_normalisation, scene.material.shininess);
        o.text(
            "/* specular_normalisation = \"energy\": OpenGL 1.x has no such factor; */",
            Style::Comment,
        );
        o.text(
            &format!("/* lightlab multiplies the specular term by {factor:?}: Ks times it draws the same */"),
            Style::Comment,
        );
    }
    o.gap();
}

/// The light model's ambient and switches, and the shading model.
fn light_model(o: &mut Listing, scene: &Scene) {
    o.text("/* light model */", Style::Comment);
    let mut pieces = vec![plain("GLfloat lmodel_Ka[] = ", Style::Code)];
    vec4(&mut pieces, Cell::ModelAmbient, None);
    o.line(pieces);
    call(o, "glLightModelfv", "GL_LIGHT_MODEL_AMBIENT, lmodel_Ka", Style::Code);
    call_num(
        o,
        "glLightModeli",
        "GL_LIGHT_MODEL_LOCAL_VIEWER",
        Cell::LocalViewer,
        Style::Code,
    );
    call_num(
        o,
        "glLightModeli",
        "GL_LIGHT_MODEL_TWO_SIDE",
        Cell::TwoSided,
        Style::Code,
    );
    match scene.shading {
        Shading::Vertex => o.line(vec![
            plain("glShadeModel(GL_SMOOTH);", Style::Keyword),
            plain("   /* per-vertex (Gouraud) */", Style::Comment),
        ]),
        Shading::Flat => o.line(vec![
            plain("glShadeModel(GL_FLAT);", Style::Keyword),
            plain(
                "   /* GL lights each vertex and fills with the last one's colour; lightlab lights the centroid */",
                Style::Comment,
            ),
        ]),
        Shading::Pixel => o.text(
            "/* per-pixel (Phong) shading: beyond GL 1.x, as a fragment shader would */",
            Style::Comment,
        ),
    }
}

/// A number as C source: the command view's text where that is the value exactly, else the
/// shortest text that reads back as the same `f64`.
fn c_number(cell: Cell, scene: &Scene) -> String {
    let shown = cell.display(scene);
    match cell.get(scene) {
        Some(v) if shown.parse::<f64>().ok() != Some(v) && !matches!(cell, Cell::SpotCutoff(_)) => {
            let s = format!("{v:?}");
            if s.contains(['.', 'e']) { s } else { format!("{s}.0") }
        }
        _ => shown,
    }
}

/// The listing as C text, one line per line, `indent` before each.
pub fn to_text(scene: &Scene, indent: &str) -> String {
    let mut s = String::new();
    for line in lines(scene) {
        if !line.is_empty() {
            s.push_str(indent);
        }
        for piece in line {
            match piece {
                Piece::Text(t, _) => s.push_str(&t),
                Piece::Cell(f) => s.push_str(&c_number(f, scene)),
                Piece::Alpha => s.push_str("1.00"),
                Piece::Link(_) => {}
            }
        }
        s.push('\n');
    }
    s
}

/// The scene as a C function for a GL 1.x program to call before drawing the object:
/// `lightlab_setup(aspect, zNear, zFar)` sets the projection, the camera, the lights, the
/// material and the light model. What `lightlab code SCENE.toml` prints.
pub fn to_c(scene: &Scene, name: &str) -> String {
    let name = name.replace("*/", "* /");
    format!(
        "/* lightlab scene {name}: its lights, material and camera as OpenGL 1.x calls.\n \
         * Call lightlab_setup() before drawing the object (centred on the origin, radius 1). */\n\
         #include <GL/gl.h>\n#include <GL/glu.h>\n\n\
         void lightlab_setup(GLdouble aspect, GLdouble zNear, GLdouble zFar)\n{{\n{}}}\n",
        to_text(scene, "    ")
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use glam::DVec3;
    use lightlab_model::shading::{Light, LightKind};

    #[test]
    fn lights_fall_on_either_side_of_look_at() {
        let mut s = Scene::default();
        s.lights.push(Light {
            space: LightSpace::Eye,
            ..Light::white(LightKind::Point {
                position: DVec3::ZERO,
                attenuation: Default::default(),
            })
        });
        let text = to_text(&s, "");
        let at = |needle: &str| text.find(needle).unwrap_or_else(|| panic!("{needle} in\n{text}"));
        let identity = at("glMatrixMode(GL_MODELVIEW);\nglLoadIdentity();");
        let eye = at("glLightfv(GL_LIGHT1, GL_POSITION");
        let look = at("gluLookAt(");
        let world = at("glLightfv(GL_LIGHT0, GL_POSITION");
        assert!(identity < eye && eye < look && look < world, "{text}");
        assert!(
            text.contains("GLfloat light1_pos[] = { 0.00, 0.00, 0.00, 1.00 };"),
            "{text}"
        );
    }

    /// A normalised scene's listing says OpenGL 1.x has no such factor and gives it (textbook
    /// ns = 32: (32+2)/2 = 17); a plain scene's says nothing of it.
    #[test]
    fn a_normalised_scene_says_gl_has_no_such_factor() {
        let mut s = Scene::default();
        assert!(!to_text(&s, "").contains("specular_normalisation"));
        s.specular_normalisation = SpecularNormalisation::Energy;
        let text = to_text(&s, "");
        assert!(text.contains("OpenGL 1.x has no such factor"), "{text}");
        assert!(text.contains("multiplies the specular term by 17.0"), "{text}");
    }
}
