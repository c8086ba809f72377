//! The meshes of the scene's object, built once per object (not per frame).

use std::sync::Arc;

use lightlab_model::mesh::{self, Mesh, Solid};
use lightlab_model::scene::{Object, Shape};

/// The full-detail mesh the renderers draw and a coarse one for the world view.
#[derive(Default)]
pub struct MeshCache {
    object: Option<Object>,
    full: Option<Result<Arc<Mesh>, String>>,
    /// `Mesh::solid` of the full mesh, once asked.
    full_solid: Option<Solid>,
    coarse: Option<Arc<Mesh>>,
}

impl MeshCache {
    fn refresh(&mut self, object: &Object) {
        if self.object.as_ref() == Some(object) {
            return;
        }
        self.object = Some(object.clone());
        let full = mesh::build(object).map(Arc::new).map_err(|e| e.to_string());
        self.coarse = match object {
            Object::Shape { shape, detail } => {
                let coarse = match shape {
                    Shape::Cube | Shape::Plane => (*detail).min(6),
                    _ => (*detail).min(48),
                };
                Some(Arc::new(mesh::build_shape(*shape, coarse.max(shape.detail_range().0))))
            }
            Object::Obj { .. } => full.as_ref().ok().cloned(),
        };
        self.full = Some(full);
        self.full_solid = None;
    }

    /// The object's mesh, or why it could not be built.
    pub fn full(&mut self, object: &Object) -> Result<Arc<Mesh>, String> {
        self.refresh(object);
        self.full.clone().unwrap_or_else(|| Err("no mesh".into()))
    }

    /// What kind of solid the object's full mesh is ([`Mesh::solid`], worked out once per
    /// mesh, not per frame); open when it could not be built.
    pub fn full_solid(&mut self, object: &Object) -> Solid {
        self.refresh(object);
        let full = &self.full;
        *self.full_solid.get_or_insert_with(|| match full {
            Some(Ok(m)) => m.solid(),
            _ => Solid::Open,
        })
    }

    /// A mesh of at most a few thousand triangles for the world view's painter.
    pub fn coarse(&mut self, object: &Object) -> Option<Arc<Mesh>> {
        self.refresh(object);
        self.coarse.clone()
    }
}
