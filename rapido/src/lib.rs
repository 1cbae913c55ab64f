#![doc = include_str!("../README.md")]

mod bvh4;
mod escena;
mod watertight;

pub use bvh4::Bvh4;
pub use escena::CompiledScene;

use bvh4::{Box32, RaySlabs};
use practica2_color::Material;
use practica5_trazado::{Hit, Ray, World};
use tema1_mallas::{MeshWorld, TriangleHit};
use tema4_estructuras::{BVH_THRESHOLD, Primitive, Shape, Structure, bounded_count, primitives};
use watertight::Sheared;

/// Un triángulo de malla tal como lo prueba la BVH: sus vértices y su clave
/// (`objeto << 32 | triángulo`); `other` es el índice en `FastWorld::others`
/// si la primitiva no es un triángulo de malla (una esfera, un triángulo
/// suelto), o `u32::MAX`.
#[derive(Debug, Clone, Copy)]
struct Leaf {
    v: [[f64; 3]; 3],
    key: u64,
    other: u32,
}

/// Las primitivas acotadas en el orden de las hojas, y la BVH.
#[derive(Debug)]
struct Tree<'a> {
    bvh: Bvh4,
    leaves: Vec<Leaf>,
    others: Vec<Primitive<'a>>,
}

/// El mundo listo para renderizar (ver el README del *crate*): los mismos
/// choques que [`tema4_estructuras::StructuredWorld::auto`], con menos
/// trabajo por rayo.
#[derive(Debug)]
pub struct FastWorld<'a> {
    /// El mundo de la escena: los objetos, las mallas y los materiales.
    pub brute: MeshWorld<'a>,
    /// Lo que no tiene caja (los planos), en el orden de la escena: se
    /// prueba siempre, antes del árbol.
    list: Vec<Primitive<'a>>,
    /// La BVH, si hay al menos [`BVH_THRESHOLD`] primitivas acotadas.
    tree: Option<Tree<'a>>,
    /// Con pocas primitivas responde el mundo de la escena tal cual, como
    /// [`tema4_estructuras::StructuredWorld`] sin estructura: la escena de la
    /// Práctica IV si no hay triángulos (lo más rápido que se midió para las
    /// cinco del Apéndice 2: las esferas en estructura de arreglos costaron
    /// más, ver el capítulo «Velocidad»), el de las mallas si los hay.
    delegate: bool,
}

/// El siguiente número de punto flotante hacia +∞ (para `t ≥ 0` finito).
fn next_up(t: f64) -> f64 {
    if t.is_finite() && t >= 0.0 {
        f64::from_bits(t.to_bits() + 1)
    } else {
        t
    }
}

/// La regla de empate de la fuerza bruta como un orden: gana la distancia
/// menor y, a la misma distancia, la clave menor. `limit(key)` es la
/// distancia que debe tener una primitiva de clave `key` para ganar.
#[derive(Debug, Clone, Copy)]
struct Closest {
    t: f64,
    key: u64,
    hit: Option<TriangleHit>,
}

impl Closest {
    #[inline(always)]
    fn limit(&self, key: u64) -> f64 {
        if key < self.key {
            next_up(self.t)
        } else {
            self.t
        }
    }

    #[inline(always)]
    fn take(&mut self, key: u64, h: Option<TriangleHit>) -> f64 {
        if let Some(h) = h {
            self.t = h.t;
            self.key = key;
            self.hit = Some(h);
        }
        self.t
    }
}

/// La intersección de una primitiva con la prueba de la fuerza bruta, con
/// el rayo acotado a `limit`.
#[inline(always)]
fn probe(p: &Primitive<'_>, ray: &Ray, limit: f64) -> Option<TriangleHit> {
    p.intersect(&Ray {
        distance: limit,
        ..*ray
    })
}

impl<'a> FastWorld<'a> {
    /// El mundo de `brute`, con la BVH si tiene al menos [`BVH_THRESHOLD`]
    /// primitivas acotadas (como [`tema4_estructuras::Structure::for_count`]).
    pub fn new(brute: MeshWorld<'a>) -> FastWorld<'a> {
        let tree = bounded_count(&brute) >= BVH_THRESHOLD;
        FastWorld::with_tree(brute, tree)
    }

    /// El mundo de `brute`, con la BVH si `tree` (para las pruebas: con
    /// pocas primitivas, [`FastWorld::new`] no la usa).
    pub fn with_tree(brute: MeshWorld<'a>, tree: bool) -> FastWorld<'a> {
        let (list, tree) = if tree {
            let (tree, unbounded) = Self::tree(primitives(&brute));
            (unbounded, Some(tree))
        } else {
            (Vec::new(), None)
        };
        FastWorld {
            delegate: tree.is_none(),
            brute,
            list,
            tree,
        }
    }

    /// Separa lo acotado (al árbol) de lo que no lo está (se prueba
    /// siempre), como el tema 4.4: un triángulo sin ninguna coordenada que
    /// sea número nunca se toca y se queda fuera. Una caja fuera del rango
    /// de `f32` también se prueba siempre.
    fn tree(all: Vec<Primitive<'a>>) -> (Tree<'a>, Vec<Primitive<'a>>) {
        use rayon::prelude::*;

        let boxes: Vec<_> = all.par_iter().map(|p| p.bounds()).collect();
        let (mut bounded, mut unbounded) = (Vec::with_capacity(all.len()), Vec::new());
        let mut kept = Vec::with_capacity(all.len());
        for (p, b) in all.into_iter().zip(boxes) {
            let small = b.lo.max_abs().max(b.hi.max_abs()) < 1e30;
            if b.is_finite() && small {
                bounded.push(p);
                kept.push(Box32::outward(&b));
            } else if matches!(p.shape, Shape::Sphere(_) | Shape::Plane(_)) || !b.is_empty() {
                unbounded.push(p);
            }
        }
        let bvh = Bvh4::build(&kept);
        drop(kept);
        let mut others = Vec::new();
        let leaves = bvh
            .order
            .iter()
            .map(|&i| {
                let p = bounded[i as usize];
                match p.shape {
                    Shape::Mesh(v) => Leaf {
                        v: v.map(|q| [q.x, q.y, q.z]),
                        key: p.key,
                        other: u32::MAX,
                    },
                    _ => {
                        others.push(p);
                        Leaf {
                            v: [[0.0; 3]; 3],
                            key: p.key,
                            other: (others.len() - 1) as u32,
                        }
                    }
                }
            })
            .collect();
        (
            Tree {
                bvh,
                leaves,
                others,
            },
            unbounded,
        )
    }

    /// Los bytes de la estructura (primitivas copiadas y árbol).
    pub fn memory_bytes(&self) -> usize {
        self.list.len() * std::mem::size_of::<Primitive<'_>>()
            + self.tree.as_ref().map_or(0, |t| {
                t.bvh.memory_bytes()
                    + t.leaves.len() * std::mem::size_of::<Leaf>()
                    + t.others.len() * std::mem::size_of::<Primitive<'_>>()
            })
    }

    /// `true` si usa la BVH.
    pub fn has_tree(&self) -> bool {
        self.tree.is_some()
    }

    /// La estructura en los términos del tema 4.4: [`Structure::Bvh`] si usa
    /// su BVH (la de cuatro hijos de este *crate*), [`Structure::None`] si
    /// prueba todo.
    pub fn structure(&self) -> Structure {
        if self.has_tree() {
            Structure::Bvh
        } else {
            Structure::None
        }
    }

    /// El material del objeto `object` (la numeración de la escena).
    fn material_of(&self, object: usize) -> usize {
        self.brute.material_of(object)
    }

    /// El [`Hit`] que arma el mundo de la escena para el choque `h` con la
    /// primitiva de clave `key`.
    fn resolve(&self, ray: &Ray, key: u64, h: TriangleHit) -> Hit {
        let (object, part) = ((key >> 32) as usize, key as u32 as usize);
        self.brute.hit_of(ray, object, part, h)
    }

    /// `true` si no hay objetos añadidos (triángulos, mallas…).
    fn only_base(&self) -> bool {
        self.brute.shapes.is_empty()
    }

    /// El mejor choque de la lista que se prueba siempre.
    #[inline]
    fn closest_in_list(&self, ray: &Ray, best: &mut Closest) {
        for p in &self.list {
            let limit = best.limit(p.key);
            best.take(p.key, probe(p, ray, limit));
        }
    }
}

impl World for FastWorld<'_> {
    fn materials(&self) -> &[Material] {
        self.brute.materials()
    }

    fn material_at(&self, hit: &Hit) -> Material {
        self.brute.material_at(hit)
    }

    fn closest_hit(&self, ray: &mut Ray) -> Option<Hit> {
        if self.delegate {
            return if self.only_base() {
                self.brute.base.closest_hit(ray)
            } else {
                self.brute.closest_hit(ray)
            };
        }
        let mut best = Closest {
            t: ray.distance,
            key: 0,
            hit: None,
        };
        let r: &Ray = ray;
        self.closest_in_list(r, &mut best);
        if let Some(tree) = &self.tree {
            let slabs = RaySlabs::new(r);
            // La cizalla, al llegar al primer triángulo (muchos rayos no
            // llegan a ninguno).
            let mut sheared: Option<Sheared> = None;
            tree.bvh.closest(&slabs, best.t, |i| {
                let leaf = &tree.leaves[i];
                let limit = best.limit(leaf.key);
                let h = if leaf.other == u32::MAX {
                    sheared
                        .get_or_insert_with(|| Sheared::new(r))
                        .intersect(&leaf.v, limit)
                } else {
                    probe(&tree.others[leaf.other as usize], r, limit)
                };
                best.take(leaf.key, h)
            });
        }
        let h = best.hit?;
        let hit = self.resolve(ray, best.key, h);
        ray.distance = h.t;
        ray.object = Some(hit.object);
        Some(hit)
    }

    fn for_each_blocker(&self, ray: &Ray, visit: &mut dyn FnMut(usize) -> bool) {
        if self.delegate {
            return if self.only_base() {
                self.brute.base.for_each_blocker(ray, visit)
            } else {
                self.brute.for_each_blocker(ray, visit)
            };
        }
        // Los objetos que ya bloquearon (una malla es un objeto): sin
        // memoria dinámica hasta el noveno.
        let mut seen = ([0usize; 8], 0usize, Vec::new());
        let mut first_time = |object: usize| {
            let (inline, n, more) = &mut seen;
            if inline[..(*n).min(8)].contains(&object) || more.contains(&object) {
                return false;
            }
            if *n < 8 {
                inline[*n] = object;
            } else {
                more.push(object);
            }
            *n += 1;
            true
        };
        for p in &self.list {
            if p.intersect(ray).is_some()
                && first_time(p.object())
                && !visit(self.material_of(p.object()))
            {
                return;
            }
        }
        let Some(tree) = &self.tree else { return };
        let slabs = RaySlabs::new(ray);
        let mut sheared: Option<Sheared> = None;
        tree.bvh.any(&slabs, ray.distance, |i| {
            let leaf = &tree.leaves[i];
            let hit = if leaf.other == u32::MAX {
                sheared
                    .get_or_insert_with(|| Sheared::new(ray))
                    .intersect(&leaf.v, ray.distance)
                    .is_some()
            } else {
                tree.others[leaf.other as usize].intersect(ray).is_some()
            };
            let object = (leaf.key >> 32) as usize;
            !(hit && first_time(object)) || visit(self.material_of(object))
        });
    }
}
