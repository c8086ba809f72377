//! Which scene fields may change: all of them, or in an open exercise only its free fields.
//! Asked of a field ([`Locks::is_locked`]) or of a cell ([`Locks::is_cell_locked`], through the
//! fields the cell's edit writes). The explorer enforces the locks by value whatever changed
//! the scene ([`super::with_locks`]); the widgets ask them to show locked fields disabled.

use super::{Cell, FieldPath};
use crate::scene::Scene;

/// The fields that may change.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Locks {
    /// `None`: every field; `Some(fields)`: only these (an exercise is open).
    free: Option<Vec<FieldPath>>,
}

impl Locks {
    /// Only `free` may change (`None`: everything may).
    pub fn new(free: Option<Vec<FieldPath>>) -> Self {
        Self { free }
    }

    /// Whether an exercise locks anything.
    pub fn any(&self) -> bool {
        self.free.is_some()
    }

    /// Whether `field` may not change.
    pub fn is_locked(&self, field: FieldPath) -> bool {
        self.free.as_ref().is_some_and(|f| !f.contains(&field))
    }

    /// Whether `field` may change.
    pub fn allows(&self, field: FieldPath) -> bool {
        !self.is_locked(field)
    }

    /// Whether `cell` of `scene` may not be edited: an edit of it writes a locked field
    /// ([`Cell::writes`]; a light's `w` writes its type, which is never free).
    pub fn is_cell_locked(&self, cell: Cell, scene: &Scene) -> bool {
        self.any() && cell.writes(scene).into_iter().any(|f| self.is_locked(f))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::fields::{LightField, MaterialField, locked_changes};
    use crate::shading::{Attenuation, Light, LightKind, Model};
    use glam::DVec3;

    /// Whether some nudge or whole step of `cell` either way would change a locked field: the
    /// answer found out by attempting writes, which the query must give without writing.
    fn locked_by_writing(free: &[FieldPath], cell: Cell, scene: &Scene) -> bool {
        cell.get(scene).is_some_and(|v| {
            let d = 1e-3 * (1.0 + v.abs());
            [v + d, v - d, v + 1.0, v - 1.0].into_iter().any(|x| {
                let mut s = scene.clone();
                cell.set(&mut s, x);
                !locked_changes(scene, &s, free).is_empty()
            })
        })
    }

    /// Every cell of a scene with `lights` lights.
    fn every_cell(lights: usize) -> Vec<Cell> {
        let mut v = Vec::new();
        for l in 0..lights {
            for i in 0..4 {
                v.push(Cell::LightPos(l, i));
            }
            for i in 0..3 {
                v.extend([
                    Cell::LightAmbient(l, i),
                    Cell::LightDiffuse(l, i),
                    Cell::LightSpecular(l, i),
                    Cell::LightColor(l, i),
                    Cell::SpotDir(l, i),
                    Cell::Atten(l, i),
                ]);
            }
            v.extend([Cell::SpotExponent(l), Cell::SpotCutoff(l)]);
        }
        for i in 0..3 {
            v.extend([
                Cell::MatAmbient(i),
                Cell::MatDiffuse(i),
                Cell::MatSpecular(i),
                Cell::MatEmission(i),
                Cell::ModelAmbient(i),
                Cell::Eye(i),
                Cell::Target(i),
                Cell::Up(i),
            ]);
        }
        v.extend([Cell::Shininess, Cell::LocalViewer, Cell::TwoSided, Cell::Fov]);
        v
    }

    #[test]
    fn nothing_is_locked_outside_an_exercise() {
        let locks = Locks::default();
        let scene = Scene::default();
        assert!(!locks.any());
        assert!(!locks.is_locked(FieldPath::Object));
        assert!(every_cell(1).into_iter().all(|c| !locks.is_cell_locked(c, &scene)));
    }

    #[test]
    fn a_cell_is_locked_when_its_edit_writes_a_locked_field() {
        let mut scene = Scene::default();
        let free = vec![
            FieldPath::Material(MaterialField::Diffuse),
            FieldPath::Light(0, LightField::Position),
            FieldPath::Light(0, LightField::Cutoff),
            FieldPath::Light(0, LightField::Diffuse),
        ];
        let locks = Locks::new(Some(free));
        assert!(!locks.is_locked(FieldPath::Material(MaterialField::Diffuse)));
        assert!(locks.is_locked(FieldPath::Material(MaterialField::Specular)));
        assert!(!locks.is_cell_locked(Cell::MatDiffuse(1), &scene));
        assert!(locks.is_cell_locked(Cell::MatSpecular(1), &scene));
        // The default light is a point light: x, y, z are its position, w its type.
        assert!(matches!(scene.lights[0].kind, LightKind::Point { .. }));
        assert!(!locks.is_cell_locked(Cell::LightPos(0, 0), &scene));
        assert!(locks.is_cell_locked(Cell::LightPos(0, 3), &scene));
        // Its cutoff is free, but an edit of it would make the point light a spotlight.
        assert!(locks.is_cell_locked(Cell::SpotCutoff(0), &scene));
        // The textbook Il writes diffuse and specular; only diffuse is free.
        assert!(locks.is_cell_locked(Cell::LightColor(0, 0), &scene));
        // A spotlight: its cutoff may be edited, its exponent may not.
        Cell::SpotCutoff(0).set(&mut scene, 30.0);
        assert!(!locks.is_cell_locked(Cell::SpotCutoff(0), &scene));
        assert!(locks.is_cell_locked(Cell::SpotExponent(0), &scene));
        // A light the scene does not have has no cells to lock.
        assert!(!locks.is_cell_locked(Cell::LightDiffuse(5, 0), &scene));
    }

    #[test]
    fn the_query_agrees_with_attempting_the_write_for_every_cell() {
        let mut scenes = vec![Scene::default()];
        // Three lights of the three kinds, in the OpenGL model.
        let mut three = Scene {
            model: Model::OpenGl,
            ..Scene::default()
        };
        three.lights.push(Light::white(LightKind::Directional {
            direction: DVec3::new(1.0, -1.0, -1.0),
        }));
        three.lights.push(Light::white(LightKind::Spot {
            position: DVec3::new(0.0, 3.0, 1.0),
            direction: DVec3::NEG_Y,
            cutoff: 25.0,
            exponent: 4.0,
            attenuation: Attenuation([1.0, 0.1, 0.0]),
        }));
        scenes.push(three);
        let mut spot = Scene::default();
        Cell::SpotCutoff(0).set(&mut spot, 40.0);
        scenes.push(spot);
        let mut directional = Scene::default();
        Cell::LightPos(0, 3).set(&mut directional, 0.0);
        scenes.push(directional);
        for scene in &scenes {
            let n = scene.lights.len();
            let all = crate::fields::all(n);
            let mut frees: Vec<Vec<FieldPath>> = vec![Vec::new()];
            frees.extend(all.iter().filter(|f| f.can_be_free()).map(|f| vec![*f]));
            frees.push(all.iter().copied().filter(|f| f.can_be_free()).collect());
            for free in frees {
                let locks = Locks::new(Some(free.clone()));
                for cell in every_cell(n + 1) {
                    assert_eq!(
                        locks.is_cell_locked(cell, scene),
                        locked_by_writing(&free, cell, scene),
                        "{cell:?} with {free:?} free in {scene:?}"
                    );
                }
            }
        }
    }
}
