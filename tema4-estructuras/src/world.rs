//! El mundo con una estructura de aceleración: lo que recorre el trazador.

use std::any::Any;

use practica1_vector::Vector3;
use practica2_color::Material;
use practica3_primitivas::{Object, Plane, Sphere};
use practica5_trazado::{Hit, Ray, World};
use tema1_mallas::{
    Mesh, MeshWorld, SceneObject, Triangle, TriangleHit, intersect_object, object_bounds,
    watertight,
};

use crate::aabb::Aabb;
use crate::bvh::Bvh;
use crate::kdsah::KdSah;
use crate::octree::{Octree, OctreeParams};

/// Desde cuántas primitivas acotadas (esferas y triángulos) conviene la BVH
/// en el programa final: el umbral que se lee en la gráfica del libro
/// («Estructuras: tiempo contra primitivas»). Con menos, probar todas cuesta
/// menos que recorrer un árbol.
pub const BVH_THRESHOLD: usize = 16;

/// Qué estructura usa un [`StructuredWorld`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Structure {
    /// Ninguna: la fuerza bruta de [`MeshWorld`], tal cual.
    None,
    /// El octree de la tesis con esos umbrales (`None`: los de
    /// [`OctreeParams::for_boxes`], a la medida de la escena).
    Octree(Option<OctreeParams>),
    /// La BVH con SAH por cubetas.
    Bvh,
    /// El árbol k-d de primitivas con SAH por cubetas ([`KdSah`]).
    KdTree,
}

impl Structure {
    /// La que elige el programa final para una escena con `primitives`
    /// primitivas acotadas: ninguna para pocas (las cinco de la tesis), la
    /// BVH desde [`BVH_THRESHOLD`].
    pub fn for_count(primitives: usize) -> Structure {
        if primitives >= BVH_THRESHOLD {
            Structure::Bvh
        } else {
            Structure::None
        }
    }

    /// Su nombre para las personas.
    pub fn name(&self) -> &'static str {
        match self {
            Structure::None => "fuerza bruta",
            Structure::Octree(_) => "octree",
            Structure::Bvh => "BVH",
            Structure::KdTree => "árbol k-d",
        }
    }
}

/// La forma de una primitiva, con lo justo para intersectarla con la misma
/// prueba que usa la fuerza bruta. Las primitivas de la tesis y del tema 4.1
/// se copian (para no pasar por una llamada dinámica en cada prueba); lo que
/// añada una crate posterior se prueba por su [`SceneObject`].
#[derive(Debug, Clone, Copy)]
pub enum Shape<'a> {
    /// Una esfera de la escena.
    Sphere(Sphere),
    /// Un plano de la escena (no tiene caja: se queda fuera del árbol).
    Plane(Plane),
    /// Un triángulo suelto (Möller–Trumbore, como [`Triangle::moller_trumbore`]).
    Loose([Vector3; 3]),
    /// Un triángulo de una malla (la prueba estanca, como [`tema1_mallas::Mesh::closest`]).
    Mesh([Vector3; 3]),
    /// La parte `.1` de otro objeto (de una crate posterior).
    Other(&'a dyn SceneObject, usize),
}

/// Una primitiva y su lugar en el orden de la fuerza bruta: `key` es
/// `objeto << 32 | parte` (la parte, p. ej. el triángulo dentro de una
/// malla; 0 si el objeto tiene una sola). Ante dos choques a la misma
/// distancia gana la de `key` menor, como en la fuerza bruta, que prueba en
/// ese orden y sólo acepta lo estrictamente más cercano.
#[derive(Debug, Clone, Copy)]
pub struct Primitive<'a> {
    /// La forma.
    pub shape: Shape<'a>,
    /// El orden de la fuerza bruta.
    pub key: u64,
}

impl Primitive<'_> {
    /// El índice del objeto en la escena (una malla es un objeto).
    pub fn object(&self) -> usize {
        (self.key >> 32) as usize
    }

    /// La parte dentro del objeto.
    pub fn part(&self) -> usize {
        self.key as u32 as usize
    }

    /// Su caja, un poco agrandada ([`Aabb::padded`]); la de un plano no es
    /// finita.
    pub fn bounds(&self) -> Aabb {
        match self.shape {
            Shape::Sphere(s) => exact(object_bounds(&Object::Sphere(s))).padded(),
            Shape::Plane(_) => Aabb::EMPTY,
            Shape::Loose(v) | Shape::Mesh(v) => Aabb::of_points(&v).padded(),
            Shape::Other(o, part) => {
                let b = exact(o.part_bounds(part));
                if b.is_finite() {
                    b.padded()
                } else {
                    Aabb::EMPTY
                }
            }
        }
    }

    /// La intersección con la prueba de la fuerza bruta: la distancia y, en
    /// un triángulo, las coordenadas baricéntricas.
    #[inline]
    pub fn intersect(&self, ray: &Ray) -> Option<TriangleHit> {
        match self.shape {
            Shape::Sphere(s) => intersect_object(&Object::Sphere(s), ray),
            Shape::Plane(p) => intersect_object(&Object::Plane(p), ray),
            Shape::Loose([v0, v1, v2]) => Triangle {
                material: 0,
                v0,
                v1,
                v2,
                normal: Vector3::ZERO,
            }
            .moller_trumbore(ray),
            Shape::Mesh([a, b, c]) => watertight(a, b, c, ray),
            Shape::Other(o, part) => o.intersect_part(part, ray),
        }
    }
}

/// La caja `(mínimo, máximo)` de un [`SceneObject`] como [`Aabb`].
fn exact((lo, hi): (Vector3, Vector3)) -> Aabb {
    Aabb { lo, hi }
}

/// El siguiente número de punto flotante hacia +∞ (para `t ≥ 0` finito).
fn next_up(t: f64) -> f64 {
    if t.is_finite() && t >= 0.0 {
        f64::from_bits(t.to_bits() + 1)
    } else {
        t
    }
}

/// El mejor choque hasta ahora.
struct Best {
    t: f64,
    key: u64,
    hit: Option<TriangleHit>,
}

impl Best {
    /// Prueba `p`: acepta lo más cercano y, a la misma distancia, lo que va
    /// antes en el orden de la fuerza bruta. Devuelve la mejor distancia.
    #[inline]
    fn test(&mut self, p: &Primitive<'_>, ray: &Ray) -> f64 {
        let distance = if p.key < self.key {
            next_up(self.t)
        } else {
            self.t
        };
        let probe = Ray { distance, ..*ray };
        if let Some(h) = p.intersect(&probe) {
            self.t = h.t;
            self.key = p.key;
            self.hit = Some(h);
        }
        self.t
    }
}

/// El árbol y sus primitivas.
#[derive(Debug)]
enum Tree {
    Bvh(Bvh),
    Octree(Octree),
    Kd(KdSah),
}

#[derive(Debug)]
struct Index<'a> {
    /// Lo que no tiene caja finita (los planos, algo con coordenadas
    /// infinitas): se prueba siempre, antes del árbol.
    unbounded: Vec<Primitive<'a>>,
    /// Lo que está en el árbol (en el orden de la BVH o del árbol k-d, si es
    /// uno de ellos).
    primitives: Vec<Primitive<'a>>,
    tree: Tree,
}

/// Un [`MeshWorld`] con una estructura de aceleración: el mismo mundo (los
/// mismos objetos, materiales y choques, la misma imagen), con menos
/// pruebas por rayo.
///
/// Da exactamente el mismo choque más cercano que la fuerza bruta (la misma
/// primitiva, la misma distancia, el mismo empate) y llama a `visit` en
/// `for_each_blocker` con los mismos objetos, una vez cada uno (una malla es
/// un objeto); sólo el orden de esas llamadas puede ser otro.
#[derive(Debug)]
pub struct StructuredWorld<'a> {
    /// El mundo sin estructura: los objetos, y el que responde si la
    /// estructura es [`Structure::None`].
    pub brute: MeshWorld<'a>,
    structure: Structure,
    index: Option<Index<'a>>,
}

impl<'a> StructuredWorld<'a> {
    /// El mundo `brute` con la estructura `structure`.
    pub fn new(brute: MeshWorld<'a>, structure: Structure) -> StructuredWorld<'a> {
        let index = match structure {
            Structure::None => None,
            Structure::Bvh | Structure::Octree(_) | Structure::KdTree => {
                Some(Self::index(&brute, structure))
            }
        };
        StructuredWorld {
            brute,
            structure,
            index,
        }
    }

    /// El mundo `brute` con la estructura que elige [`Structure::for_count`].
    pub fn auto(brute: MeshWorld<'a>) -> StructuredWorld<'a> {
        // Sólo importa si llegan al umbral: no hace falta revisar cada
        // triángulo de una malla grande.
        let structure = Structure::for_count(bounded_count_up_to(&brute, BVH_THRESHOLD));
        StructuredWorld::new(brute, structure)
    }

    /// La estructura que usa.
    pub fn structure(&self) -> Structure {
        self.structure
    }

    /// Los bytes que ocupa la estructura (primitivas copiadas y árbol).
    pub fn memory_bytes(&self) -> usize {
        self.index.as_ref().map_or(0, |ix| {
            let prims =
                (ix.primitives.len() + ix.unbounded.len()) * std::mem::size_of::<Primitive<'_>>();
            prims
                + match &ix.tree {
                    Tree::Bvh(b) => b.memory_bytes(),
                    Tree::Octree(o) => o.memory_bytes(),
                    Tree::Kd(k) => k.memory_bytes(),
                }
        })
    }

    fn index(brute: &MeshWorld<'a>, structure: Structure) -> Index<'a> {
        use rayon::prelude::*;
        // La lista de primitivas no se arma en el orden de la fuerza bruta:
        // sus cajas salen de la numeración (en los hilos de rayon) y las
        // primitivas se arman una sola vez, ya en el orden del árbol (con
        // una malla grande, la lista sin ordenar eran decenas de MB más en el
        // pico y una pasada en un solo hilo).
        let numbering = Numbering::new(brute);
        let mut boxes: Vec<Aabb> = (0..numbering.len())
            .into_par_iter()
            .with_min_len(1 << 12)
            .map(|i| numbering.get(i).bounds())
            .collect();
        // `kept[j]`: el número de la `j`-ésima primitiva con caja finita
        // (`None` si son todas, lo común).
        let (mut kept, mut unbounded) = (None, Vec::new());
        if !boxes.iter().all(Aabb::is_finite) {
            let mut numbers = Vec::new();
            let mut i = 0;
            boxes.retain(|b| {
                let (p, number) = (numbering.get(i), i as u32);
                i += 1;
                if b.is_finite() {
                    numbers.push(number);
                    return true;
                }
                if matches!(p.shape, Shape::Sphere(_) | Shape::Plane(_)) || !b.is_empty() {
                    // Una parte sin ninguna coordenada que sea número nunca se
                    // toca; lo demás sin caja finita se prueba siempre.
                    unbounded.push(p);
                }
                false
            });
            kept = Some(numbers);
        }
        let in_order = |order: &[u32]| -> Vec<Primitive<'a>> {
            order
                .par_iter()
                .with_min_len(1 << 12)
                .map(|&j| {
                    let i = kept.as_ref().map_or(j, |k: &Vec<u32>| k[j as usize]);
                    numbering.get(i as usize)
                })
                .collect()
        };
        let (primitives, tree) = match structure {
            Structure::Octree(params) => {
                let params = params.unwrap_or_else(|| OctreeParams::for_boxes(&boxes));
                let all: Vec<u32> = (0..boxes.len() as u32).collect();
                (in_order(&all), Tree::Octree(Octree::build(&boxes, params)))
            }
            Structure::KdTree => {
                let kd = KdSah::build(&boxes);
                drop(boxes);
                (in_order(&kd.order), Tree::Kd(kd))
            }
            _ => {
                let bvh = Bvh::build_owned(boxes);
                (in_order(&bvh.order), Tree::Bvh(bvh))
            }
        };
        Index {
            unbounded,
            primitives,
            tree,
        }
    }

    /// El choque del trazador a partir del mejor encontrado: el mismo
    /// [`Hit`] que arma [`MeshWorld::closest_hit`].
    fn hit(&self, ray: &Ray, key: u64, h: TriangleHit) -> Hit {
        let (object, part) = ((key >> 32) as usize, key as u32 as usize);
        self.brute.hit_of(ray, object, part, h)
    }
}

/// Cuántas primitivas acotadas (esferas, triángulos sueltos y de mallas,
/// partes acotadas de otros objetos) tiene el mundo.
pub fn bounded_count(w: &MeshWorld<'_>) -> usize {
    bounded_count_up_to(w, usize::MAX)
}

/// [`bounded_count`], contadas sólo hasta `limit` (el mínimo de las dos).
fn bounded_count_up_to(w: &MeshWorld<'_>, limit: usize) -> usize {
    let spheres = w
        .base
        .objects
        .iter()
        .filter(|o| matches!(o, Object::Sphere(_)))
        .count();
    (spheres + w.shapes.bounded_parts_up_to(limit.saturating_sub(spheres))).min(limit)
}

/// Todas las primitivas del mundo, en el orden de la fuerza bruta: la
/// numeración de la escena ([`tema1_mallas::Shapes`]), parte por parte.
pub fn primitives<'a>(w: &MeshWorld<'a>) -> Vec<Primitive<'a>> {
    let numbering = Numbering::new(w);
    (0..numbering.len()).map(|i| numbering.get(i)).collect()
}

/// Qué es cada objeto añadido, para armar sus primitivas sin preguntarlo
/// en cada una.
#[derive(Clone, Copy)]
enum Added<'a> {
    Loose(&'a Triangle),
    Mesh(&'a Mesh),
    Other(&'a dyn SceneObject),
}

/// La numeración de las primitivas del mundo, la de [`primitives`], con
/// acceso directo: la primitiva número `i` sin armar la lista entera.
/// Primero los objetos de la escena de la Práctica IV (una primitiva cada
/// uno), luego cada objeto añadido, parte por parte; la clave es
/// `objeto << 32 | parte`.
struct Numbering<'a> {
    base: &'a [Object],
    added: Vec<Added<'a>>,
    /// `starts[k]`: el número de la primera primitiva del objeto añadido
    /// `k`; el último es el total.
    starts: Vec<usize>,
}

impl<'a> Numbering<'a> {
    fn new(w: &MeshWorld<'a>) -> Numbering<'a> {
        let base = &w.base.objects[..];
        let (mut added, mut starts) = (Vec::new(), vec![base.len()]);
        for o in w.shapes.iter() {
            let any: &dyn Any = o;
            let (kind, parts) = if let Some(t) = any.downcast_ref::<Triangle>() {
                (Added::Loose(t), 1)
            } else if let Some(mesh) = any.downcast_ref::<Mesh>() {
                (Added::Mesh(mesh), mesh.triangles.len())
            } else {
                (Added::Other(o), o.parts())
            };
            added.push(kind);
            starts.push(starts[starts.len() - 1] + parts);
        }
        Numbering {
            base,
            added,
            starts,
        }
    }

    /// Cuántas primitivas hay.
    fn len(&self) -> usize {
        self.starts[self.starts.len() - 1]
    }

    /// La primitiva número `i` (`i < len()`).
    fn get(&self, i: usize) -> Primitive<'a> {
        if let Some(o) = self.base.get(i) {
            let shape = match *o {
                Object::Sphere(s) => Shape::Sphere(s),
                Object::Plane(p) => Shape::Plane(p),
            };
            return Primitive {
                shape,
                key: (i as u64) << 32,
            };
        }
        // El último objeto que empieza en `i` o antes (los que no tienen
        // partes empiezan donde el siguiente: se saltan).
        let k = self.starts.partition_point(|&s| s <= i) - 1;
        let part = i - self.starts[k];
        let shape = match self.added[k] {
            Added::Loose(t) => Shape::Loose([t.v0, t.v1, t.v2]),
            Added::Mesh(mesh) => Shape::Mesh(mesh.vertices(part)),
            Added::Other(o) => Shape::Other(o, part),
        };
        Primitive {
            shape,
            key: ((self.base.len() + k) as u64) << 32 | part as u64,
        }
    }
}

/// Los objetos que ya bloquearon un rayo de sombra (casi siempre ninguno o
/// uno: sin memoria dinámica hasta el quinto).
#[derive(Default)]
struct Seen {
    first: [usize; 4],
    count: usize,
    more: Vec<usize>,
}

impl Seen {
    /// `true` si `object` no estaba.
    fn insert(&mut self, object: usize) -> bool {
        if self.first[..self.count.min(4)].contains(&object) || self.more.contains(&object) {
            return false;
        }
        if self.count < 4 {
            self.first[self.count] = object;
        } else {
            self.more.push(object);
        }
        self.count += 1;
        true
    }
}

impl World for StructuredWorld<'_> {
    fn materials(&self) -> &[Material] {
        self.brute.materials()
    }

    fn material_at(&self, hit: &Hit) -> Material {
        self.brute.material_at(hit)
    }

    fn closest_hit(&self, ray: &mut Ray) -> Option<Hit> {
        let Some(ix) = &self.index else {
            // Sin estructura y sin triángulos (las escenas de la tesis): la
            // escena de la Práctica IV directamente, sin las capas del
            // capítulo 4 (el mismo resultado, ~10 % menos de instrucciones).
            if self.brute.shapes.is_empty() {
                return self.brute.base.closest_hit(ray);
            }
            return self.brute.closest_hit(ray);
        };
        let mut best = Best {
            t: ray.distance,
            key: 0,
            hit: None,
        };
        let r: &Ray = ray;
        for p in &ix.unbounded {
            best.test(p, r);
        }
        let prims = &ix.primitives;
        match &ix.tree {
            Tree::Bvh(b) => b.closest(r, best.t, |i| best.test(&prims[i], r)),
            Tree::Octree(o) => o.closest(r, best.t, |i| best.test(&prims[i], r)),
            Tree::Kd(k) => k.closest(r, best.t, |i| best.test(&prims[i], r)),
        }
        let h = best.hit?;
        let hit = self.hit(ray, best.key, h);
        ray.distance = h.t;
        ray.object = Some(hit.object);
        Some(hit)
    }

    fn for_each_blocker(&self, ray: &Ray, visit: &mut dyn FnMut(usize) -> bool) {
        let Some(ix) = &self.index else {
            if self.brute.shapes.is_empty() {
                return self.brute.base.for_each_blocker(ray, visit);
            }
            return self.brute.for_each_blocker(ray, visit);
        };
        let mut seen = Seen::default();
        let mut check = |p: &Primitive<'_>| {
            if p.intersect(ray).is_none() {
                return true;
            }
            // Una malla es un objeto: su material cuenta una vez. Y una
            // primitiva copiada en varias hojas (octree, árbol k-d) también:
            // el contador de marcos es compartido, y si otro hilo la marca
            // entre dos hojas de este rayo, vuelve a llegar aquí.
            if !seen.insert(p.object()) {
                return true;
            }
            visit(self.brute.material_of(p.object()))
        };
        for p in &ix.unbounded {
            if !check(p) {
                return;
            }
        }
        let prims = &ix.primitives;
        match &ix.tree {
            Tree::Bvh(b) => b.any(ray, |i| check(&prims[i])),
            Tree::Octree(o) => o.any(ray, |i| check(&prims[i])),
            Tree::Kd(k) => k.any(ray, |i| check(&prims[i])),
        }
    }
}
