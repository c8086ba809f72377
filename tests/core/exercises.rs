//! The shipped exercises: each is solvable within its own fields (the target's values pass,
//! and so do values a little off them), none is passed at its start, and none is passed by a
//! trivially different scene (the light switched off, a black material, the free fields at
//! zero, one of two fields right and the other left as it started).

use lightlab::fields::{FieldPath, FieldValue};
use lightlab::grade::{self, GradeError};
use lightlab::lesson::{self, Exercise};
use lightlab::scene::Scene;

/// Every exercise of every shipped lesson: (what, start scene, exercise).
fn exercises() -> Vec<(String, Scene, Exercise)> {
    let mut v = Vec::new();
    for dir in lesson::shipped() {
        let l = lesson::load(&dir).unwrap_or_else(|e| panic!("{e}"));
        for (i, s) in l.steps.iter().enumerate() {
            if let Some(e) = &s.exercise {
                v.push((
                    format!("{} step {}: {}", dir.display(), i + 1, s.title),
                    s.scene.clone(),
                    e.clone(),
                ));
            }
        }
    }
    v
}

/// Grades `scene` against the exercise's target by the images alone (no lock check).
fn passes(e: &Exercise, scene: &Scene) -> (bool, String) {
    let g = grade::grade(e.target_scene().expect("a target scene"), scene, &e.pass, e.size)
        .unwrap_or_else(|err| panic!("{err}"));
    let c = &g.comparison;
    (
        g.passed(),
        format!(
            "max_diff {} flip_mean {:.4} rmse {:.2}",
            c.max_diff, c.flip_mean, c.rmse
        ),
    )
}

/// `scene` with `field` set to the target's value scaled by `k` (each number of it).
fn scaled(scene: &Scene, e: &Exercise, field: FieldPath, k: f64) -> Scene {
    let mut s = scene.clone();
    field.copy(e.target_scene().expect("a target scene"), &mut s);
    let mut t = e.target_scene().expect("a target scene").clone();
    match field.get(e.target_scene().expect("a target scene")) {
        Some(FieldValue::Number(_)) | Some(FieldValue::Triple(_)) => scale_field(&mut t, field, k),
        _ => {}
    }
    field.copy(&t, &mut s);
    s
}

fn scale_field(s: &mut Scene, field: FieldPath, k: f64) {
    use lightlab::fields::{LightField, MaterialField};
    use lightlab::shading::LightKind;
    match field {
        FieldPath::Material(MaterialField::Diffuse) => s.material.diffuse *= k,
        FieldPath::Material(MaterialField::Shininess) => s.material.shininess *= k,
        FieldPath::Light(i, f) => match (&mut s.lights[i].kind, f) {
            (LightKind::Point { position, .. } | LightKind::Spot { position, .. }, LightField::Position) => {
                *position *= k
            }
            (LightKind::Point { attenuation, .. } | LightKind::Spot { attenuation, .. }, LightField::Attenuation) => {
                attenuation.0 = attenuation.0.map(|a| a * k)
            }
            (LightKind::Spot { cutoff, .. }, LightField::Cutoff) => *cutoff *= k,
            (LightKind::Spot { exponent, .. }, LightField::Exponent) => *exponent *= k,
            _ => panic!("{field}: not scaled by this test"),
        },
        _ => panic!("{field}: not scaled by this test"),
    }
}

#[test]
fn the_five_exercises_of_the_lecture_are_shipped() {
    let all = exercises();
    let fields: Vec<Vec<String>> = all
        .iter()
        .map(|(_, _, e)| e.fields.iter().map(|f| f.to_string()).collect())
        .collect();
    for want in [
        vec!["material.diffuse"],
        vec!["material.shininess"],
        vec!["light[0].position"],
        vec!["light[0].attenuation"],
        vec!["light[0].cutoff", "light[0].exponent"],
    ] {
        assert!(
            fields.iter().any(|f| *f == want),
            "no exercise frees exactly {want:?}: {fields:?}"
        );
    }
}

#[test]
fn every_exercise_is_solved_by_its_target_and_a_little_off_it() {
    for (what, start, e) in exercises() {
        // The target's values, set in the start scene field by field, are the target.
        let mut solved = start.clone();
        for f in &e.fields {
            f.copy(e.target_scene().expect("a target scene"), &mut solved);
        }
        assert_eq!(
            solved,
            lightlab::fields::with_locks(&start, e.target_scene().expect("a target scene"), &e.fields),
            "{what}"
        );
        let g = grade::grade_exercise(&e, &start, &solved).unwrap_or_else(|err| panic!("{what}: {err}"));
        assert!(g.passed(), "{what}: the target's values fail: {:?}", g.checks);
        assert_eq!(g.comparison.max_diff, 0, "{what}: the solved scene is not the target");
        // Within half a percent of each target value still passes: the exercise can be
        // solved by dragging, not only by typing the exact number.
        for f in &e.fields {
            for k in [0.995, 1.005] {
                let s = scaled(&solved, &e, *f, k);
                let (ok, figures) = passes(&e, &s);
                assert!(ok, "{what}: {f} x{k} fails ({figures})");
            }
        }
    }
}

#[test]
fn no_exercise_is_passed_at_its_start() {
    for (what, start, e) in exercises() {
        let g = grade::grade_exercise(&e, &start, &start).unwrap_or_else(|err| panic!("{what}: {err}"));
        assert!(!g.passed(), "{what}: passed at its start: {:?}", g.checks);
        assert!(
            !grade::hints(e.target_scene().expect("a target scene"), &start, &e.fields).is_empty(),
            "{what}: no hint at the start"
        );
    }
}

#[test]
fn no_exercise_is_passed_by_a_trivially_different_scene() {
    for (what, start, e) in exercises() {
        let mut solved = start.clone();
        for f in &e.fields {
            f.copy(e.target_scene().expect("a target scene"), &mut solved);
        }
        let mut variants: Vec<(String, Scene)> = Vec::new();
        let mut off = solved.clone();
        for l in &mut off.lights {
            l.enabled = false;
        }
        variants.push(("every light switched off".into(), off));
        let mut black = solved.clone();
        black.material.ambient *= 0.0;
        black.material.diffuse *= 0.0;
        black.material.specular *= 0.0;
        variants.push(("a black material".into(), black));
        let mut none = solved.clone();
        none.lights.clear();
        variants.push(("no lights".into(), none));
        for f in &e.fields {
            variants.push((format!("{f} at half the target's"), scaled(&solved, &e, *f, 0.5)));
            variants.push((format!("{f} at twice the target's"), scaled(&solved, &e, *f, 2.0)));
            if e.fields.len() > 1 {
                // Only this field right, the others as they started.
                let mut one = start.clone();
                f.copy(e.target_scene().expect("a target scene"), &mut one);
                variants.push((format!("only {f} right"), one));
            }
        }
        for (name, s) in variants {
            let (ok, figures) = passes(&e, &s);
            assert!(!ok, "{what}: passed by {name} ({figures})");
        }
    }
}

#[test]
fn a_solution_that_changes_a_locked_field_is_refused_naming_it() {
    for (what, start, e) in exercises() {
        let mut s = start.clone();
        for f in &e.fields {
            f.copy(e.target_scene().expect("a target scene"), &mut s);
        }
        s.lights[0].enabled = false;
        s.camera.fov_y += 1.0;
        match grade::grade_exercise(&e, &start, &s) {
            Err(GradeError::Locked(locked, _)) => {
                let names: Vec<String> = locked.iter().map(|p| p.to_string()).collect();
                assert_eq!(names, vec!["camera.fov_y", "light[0].enabled"], "{what}");
            }
            other => panic!(
                "{what}: a locked change was not refused: {:?}",
                other.map(|g| g.passed())
            ),
        }
    }
}
