//! El mundo con triángulos y mallas: lo que recorre el trazador.

use tema3_paralelo::{Hit, Intersect, Material, Object3D, Ray, World, practica4};

use crate::{Mesh, Scene, Triangle};

/// Los objetos de la escena de la tesis (esferas y planos), los triángulos
/// sueltos y las mallas, como un solo [`World`]: el trazador de Whitted, el
/// sobremuestreo y el render en paralelo lo recorren sin cambiar.
///
/// Los objetos se numeran en ese orden: primero los de la Práctica IV,
/// luego los triángulos, luego las mallas (cada malla es un objeto).
#[derive(Debug, Clone, Copy)]
pub struct MeshWorld<'a> {
    /// Las esferas, los planos y los materiales.
    pub base: &'a practica4::Scene,
    /// Los triángulos sueltos.
    pub triangles: &'a [Triangle],
    /// Las mallas.
    pub meshes: &'a [Mesh],
}

impl<'a> MeshWorld<'a> {
    /// El mundo de una escena del tema 4.1.
    pub fn new(scene: &'a Scene) -> MeshWorld<'a> {
        MeshWorld {
            base: scene.world(),
            triangles: &scene.triangles,
            meshes: &scene.meshes,
        }
    }
}

impl World for MeshWorld<'_> {
    fn materials(&self) -> &[Material] {
        self.base.materials()
    }

    // ANCHOR: closest_hit
    /// Busca en los objetos de la escena, luego en los triángulos y luego en
    /// las mallas: como cada búsqueda sólo acepta lo que esté más cerca que
    /// `ray.distance`, lo último que se encuentra es lo más cercano.
    fn closest_hit(&self, ray: &mut Ray) -> Option<Hit> {
        let mut closest = self.base.closest_hit(ray);
        let first = self.base.objects.len();
        for (i, triangle) in self.triangles.iter().enumerate() {
            if let Some(h) = triangle.moller_trumbore(ray) {
                ray.distance = h.t;
                let point = ray.point_at(h.t);
                let normal = triangle.get_normal(point);
                let mut hit = Hit::new(h.t, point, normal, first + i, triangle.material());
                hit.uv = [h.u, h.v]; // las baricéntricas: el espacio de textura (tema 4.2)
                closest = Some(hit);
            }
        }
        let first = first + self.triangles.len();
        for (i, mesh) in self.meshes.iter().enumerate() {
            if !mesh.may_hit(ray) {
                continue;
            }
            if let Some((triangle, hit)) = mesh.closest(ray) {
                closest = Some(mesh.hit(ray, triangle, hit, first + i));
            }
        }
        if let Some(hit) = &closest {
            ray.object = Some(hit.object);
        }
        closest
    }
    // ANCHOR_END: closest_hit

    fn for_each_blocker(&self, ray: &Ray, visit: &mut dyn FnMut(usize) -> bool) {
        let mut go_on = true;
        self.base.for_each_blocker(ray, &mut |m| {
            go_on = visit(m);
            go_on
        });
        for triangle in self.triangles {
            if !go_on {
                return;
            }
            if triangle.intersect(ray).is_some() {
                go_on = visit(triangle.material);
            }
        }
        // Una malla es un objeto: su material cuenta una vez, la crucen
        // cuantos triángulos la crucen (como las dos caras de una esfera).
        for mesh in self.meshes {
            if !go_on {
                return;
            }
            if mesh.any_hit(ray) {
                go_on = visit(mesh.material);
            }
        }
    }
}
