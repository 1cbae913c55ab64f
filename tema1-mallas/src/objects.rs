//! El dueño de los objetos de una escena: la lista que los numera una sola
//! vez.
//!
//! Las esferas y los planos de la Práctica IV se numeran primero, en el
//! orden del archivo (`scene.objects`). Todo lo que un tema posterior añade
//! —los triángulos y las mallas de este tema, o una primitiva de una crate
//! que no es del cuaderno— es un [`SceneObject`] que la escena guarda en
//! [`Shapes`], en el orden en que se leyó, con los números que siguen. Nadie
//! más suma índices: el mundo de fuerza bruta, las estructuras del tema 4.4,
//! las texturas del 4.2 y la huella de los trozos recorren esta lista.

use std::any::Any;
use std::fmt;
use std::sync::Arc;

use practica1_vector::Vector3;
use practica3_primitivas::{Object, Object3D};
use practica4_escena::Location;
use practica5_trazado::{Hit, Intersect, Ray};

use crate::{Mesh, Triangle, TriangleHit, watertight};

/// Un objeto de la escena además de las esferas y los planos: lo que
/// necesitan de él el trazador, las estructuras de datos, las texturas y la
/// huella de los trozos.
///
/// Un objeto puede tener varias **partes** (una malla: sus triángulos); las
/// estructuras de datos ponen cada parte en su árbol. Un objeto de una sola
/// parte (un triángulo suelto) sólo implementa la parte 0.
///
/// Implementarlo es todo lo que hace falta para que una primitiva nueva
/// entre en la escena, en la BVH, el árbol k-d y el octree, en las texturas
/// y en la huella: ver el ejemplo `disco` del libro.
pub trait SceneObject: fmt::Debug + Send + Sync + Any {
    /// Su nombre para las personas («triángulo», «malla»…).
    fn kind(&self) -> &'static str;

    /// Índice de su material.
    fn material(&self) -> usize;

    /// Cuántas partes tiene (1 salvo una malla).
    fn parts(&self) -> usize {
        1
    }

    /// La caja exacta de la parte `part`, `(mínimo, máximo)`; infinita si no
    /// tiene (un plano). Las estructuras la agrandan un poco antes de usarla.
    fn part_bounds(&self, part: usize) -> (Vector3, Vector3);

    /// La intersección con la parte `part` con `0 < t < ray.distance`: la
    /// distancia y dos coordenadas de la superficie (las baricéntricas en un
    /// triángulo) que [`SceneObject::hit`] recibe de vuelta.
    fn intersect_part(&self, part: usize, ray: &Ray) -> Option<TriangleHit>;

    /// La parte más cercana que toca el rayo, probándolas todas en orden y
    /// aceptando sólo lo estrictamente más cercano: la fuerza bruta, que es
    /// la referencia de las estructuras.
    fn closest(&self, ray: &Ray) -> Option<(usize, TriangleHit)> {
        let mut probe = *ray;
        let mut best = None;
        for part in 0..self.parts() {
            if let Some(h) = self.intersect_part(part, &probe) {
                probe.distance = h.t;
                best = Some((part, h));
            }
        }
        best
    }

    /// `true` si alguna parte toca el rayo antes de `ray.distance` (las
    /// sombras: basta con la primera).
    fn any_hit(&self, ray: &Ray) -> bool {
        (0..self.parts()).any(|part| self.intersect_part(part, ray).is_some())
    }

    /// Lo que la superficie le da al sombreado en el choque `h` con la
    /// parte `part`, siendo el objeto número `object` de la escena.
    fn hit(&self, ray: &Ray, part: usize, h: TriangleHit, object: usize) -> Hit;

    /// Unidades de `uv` por unidad de longitud en la superficie: con ella
    /// las texturas (tema 4.2) eligen el nivel de mipmap.
    fn uv_density(&self) -> f64;

    /// Su descripción completa como números, para la huella de los trozos
    /// (tema 4.3): todo lo que cambia la imagen, nada más (ni el nombre de
    /// un archivo ni dónde estaba la línea).
    fn describe(&self, out: &mut dyn FnMut(f64));

    /// Los bytes que ocupa en memoria (para `--memoria`).
    fn memory_bytes(&self) -> usize;
}

/// Los objetos que los temas añaden a la escena, numerados una vez: el
/// `i`-ésimo es el objeto `first + i`, donde `first` es el número de
/// esferas y planos de la Práctica IV.
#[derive(Debug, Clone, Default)]
pub struct Shapes {
    pub(crate) list: Vec<Arc<dyn SceneObject>>,
    /// Dónde se nombró el material de cada uno.
    refs: Vec<Location>,
}

impl Shapes {
    /// Añade `object`, leído en `at` (donde se nombró su material); devuelve
    /// su lugar en la lista.
    pub fn push(&mut self, object: impl SceneObject, at: Location) -> usize {
        self.list.push(Arc::new(object));
        self.refs.push(at);
        self.list.len() - 1
    }

    /// La lista de `objects`, sin un archivo de escena detrás (para armar
    /// un mundo en una prueba o una medición).
    pub fn from_objects<T: SceneObject>(objects: impl IntoIterator<Item = T>) -> Shapes {
        Shapes::default().and(objects)
    }

    /// Esta lista con `objects` añadidos al final (sin lugar en un archivo).
    pub fn and<T: SceneObject>(mut self, objects: impl IntoIterator<Item = T>) -> Shapes {
        for object in objects {
            let nowhere = Location {
                file: String::new(),
                line: 0,
                column: 0,
            };
            self.push(object, nowhere);
        }
        self
    }

    /// Los objetos, en su orden.
    pub fn iter(&self) -> impl ExactSizeIterator<Item = &dyn SceneObject> + Clone + '_ {
        self.list.iter().map(|o| &**o)
    }

    /// Cuántos hay.
    pub fn len(&self) -> usize {
        self.list.len()
    }

    /// `true` si no hay ninguno.
    pub fn is_empty(&self) -> bool {
        self.list.is_empty()
    }

    /// El objeto `i` de la lista.
    pub fn get(&self, i: usize) -> Option<&dyn SceneObject> {
        self.list.get(i).map(|o| &**o)
    }

    /// Cada objeto con el lugar donde se nombró su material.
    pub fn with_locations(&self) -> impl Iterator<Item = (&dyn SceneObject, &Location)> {
        self.iter().zip(&self.refs)
    }

    /// Los de un tipo: `scene.shapes.of::<Mesh>()`.
    pub fn of<T: SceneObject>(&self) -> impl Iterator<Item = &T> {
        self.list
            .iter()
            .filter_map(|o| (&**o as &dyn Any).downcast_ref::<T>())
    }

    /// Cuántas partes acotadas hay en total (triángulos y lo que tenga caja
    /// finita).
    pub fn bounded_parts(&self) -> usize {
        self.bounded_parts_up_to(usize::MAX)
    }

    /// [`Shapes::bounded_parts`], contadas sólo hasta `limit`: el mínimo
    /// de las dos cuentas (para saber si son al menos `limit` sin revisar
    /// cada triángulo de una malla grande).
    pub fn bounded_parts_up_to(&self, limit: usize) -> usize {
        self.iter()
            .flat_map(|o| (0..o.parts()).map(move |p| o.part_bounds(p)))
            .filter(|(lo, hi)| {
                [lo.x, lo.y, lo.z, hi.x, hi.y, hi.z]
                    .iter()
                    .all(|c| c.is_finite())
            })
            .take(limit)
            .count()
    }
}

/// La caja de una esfera de la Práctica IV, o la infinita de un plano.
pub fn object_bounds(object: &Object) -> (Vector3, Vector3) {
    match object {
        Object::Sphere(s) => {
            let r = Vector3::new(s.radius, s.radius, s.radius);
            (s.center - r, s.center + r)
        }
        Object::Plane(_) => {
            let far = f64::INFINITY;
            (Vector3::new(-far, -far, -far), Vector3::new(far, far, far))
        }
    }
}

impl SceneObject for Triangle {
    fn kind(&self) -> &'static str {
        "triángulo"
    }

    fn material(&self) -> usize {
        self.material
    }

    fn part_bounds(&self, _part: usize) -> (Vector3, Vector3) {
        crate::bounds(&[self.v0, self.v1, self.v2])
    }

    fn intersect_part(&self, _part: usize, ray: &Ray) -> Option<TriangleHit> {
        self.moller_trumbore(ray)
    }

    fn hit(&self, ray: &Ray, _part: usize, h: TriangleHit, object: usize) -> Hit {
        let point = ray.point_at(h.t);
        let mut hit = Hit::new(h.t, point, self.get_normal(point), object, self.material);
        hit.uv = [h.u, h.v]; // las baricéntricas: el espacio de textura (tema 4.2)
        hit
    }

    /// Las baricéntricas por unidad de longitud: la inversa de su tamaño,
    /// √(2·área).
    fn uv_density(&self) -> f64 {
        1.0 / (self.v1 - self.v0).cross(self.v2 - self.v0).module().sqrt()
    }

    fn describe(&self, out: &mut dyn FnMut(f64)) {
        out(self.material as f64);
        for v in [self.v0, self.v1, self.v2] {
            [v.x, v.y, v.z].into_iter().for_each(&mut *out);
        }
    }

    fn memory_bytes(&self) -> usize {
        std::mem::size_of::<Triangle>()
    }
}

impl SceneObject for Mesh {
    fn kind(&self) -> &'static str {
        "malla"
    }

    fn material(&self) -> usize {
        self.material
    }

    fn parts(&self) -> usize {
        self.triangles.len()
    }

    fn part_bounds(&self, part: usize) -> (Vector3, Vector3) {
        crate::bounds(&self.vertices(part))
    }

    fn intersect_part(&self, part: usize, ray: &Ray) -> Option<TriangleHit> {
        let [a, b, c] = self.vertices(part);
        watertight(a, b, c, ray)
    }

    /// La caja de la malla primero: si el rayo no la toca, ningún triángulo.
    fn closest(&self, ray: &Ray) -> Option<(usize, TriangleHit)> {
        if !self.may_hit(ray) {
            return None;
        }
        let mut probe = *ray;
        Mesh::closest(self, &mut probe)
    }

    fn any_hit(&self, ray: &Ray) -> bool {
        Mesh::any_hit(self, ray)
    }

    fn hit(&self, ray: &Ray, part: usize, h: TriangleHit, object: usize) -> Hit {
        Mesh::hit(self, ray, part, h, object)
    }

    /// Con `vt`, √(área en uv / área en el espacio); sin `vt`, las
    /// baricéntricas de un triángulo de tamaño medio.
    fn uv_density(&self) -> f64 {
        let (mut world, mut uv) = (0.0, 0.0);
        for (i, tri) in self.triangles.iter().enumerate() {
            let [a, b, c] = self.vertices(i);
            world += (b - a).cross(c - a).module();
            if !self.texcoords.is_empty() {
                let [ta, tb, tc] = tri.map(|k| self.texcoords[k as usize]);
                uv += ((tb[0] - ta[0]) * (tc[1] - ta[1]) - (tc[0] - ta[0]) * (tb[1] - ta[1])).abs();
            }
        }
        if self.texcoords.is_empty() {
            1.0 / (world / self.triangles.len().max(1) as f64).sqrt()
        } else {
            (uv / world).sqrt()
        }
    }

    fn describe(&self, out: &mut dyn FnMut(f64)) {
        out(self.material as f64);
        for v in self.positions.iter().chain(&self.normals) {
            [v.x, v.y, v.z].into_iter().for_each(&mut *out);
        }
        self.texcoords.iter().flatten().copied().for_each(&mut *out);
        self.triangles
            .iter()
            .flatten()
            .for_each(|&i| out(f64::from(i)));
    }

    fn memory_bytes(&self) -> usize {
        self.positions.len() * std::mem::size_of::<Vector3>()
            + self.normals.len() * std::mem::size_of::<Vector3>()
            + self.face_normals.len() * std::mem::size_of::<Vector3>()
            + self.texcoords.len() * std::mem::size_of::<[f64; 2]>()
            + self.triangles.len() * std::mem::size_of::<[u32; 3]>()
    }
}

/// Una esfera o un plano de la Práctica IV visto como parte: la prueba de
/// la Práctica V (para quien recorre todos los objetos de la escena juntos,
/// como las estructuras).
pub fn intersect_object(object: &Object, ray: &Ray) -> Option<TriangleHit> {
    object
        .intersect(ray)
        .map(|t| TriangleHit { t, u: 0.0, v: 0.0 })
}

/// El choque con una esfera o un plano de la Práctica IV, como lo arma su
/// mundo.
pub fn object_hit(object: &Object, ray: &Ray, t: f64, index: usize) -> Hit {
    let point = ray.point_at(t);
    Hit::new(t, point, object.get_normal(point), index, object.material())
}
