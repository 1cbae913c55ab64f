//! La jerarquía de volúmenes envolventes (BVH) con SAH por cubetas
//! (Wald 2007), aplanada para recorrerla sin recursión.

use tema1_mallas::{Ray, Vector3};

use crate::aabb::{Aabb, axis, inverse};

/// Cuántas cubetas por eje prueba la SAH.
const BINS: usize = 16;
/// Lo más que guarda una hoja si la SAH no encuentra un corte que convenga.
const MAX_LEAF: usize = 8;
/// A partir de esta profundidad se corta por la mediana: la altura del
/// árbol queda acotada (la pila del recorrido es fija) aunque la SAH
/// insistiera en cortes desiguales.
const MEDIAN_DEPTH: usize = 40;
/// El costo de bajar un nivel, en intersecciones de primitivas.
const TRAVERSAL_COST: f64 = 1.0;
/// La altura máxima del árbol: 40 niveles de SAH más, a lo sumo, 32 de
/// medianas (2³² primitivas).
const STACK: usize = 80;

/// Un nodo del árbol aplanado (48 + 8 bytes). El primer hijo de un nodo
/// interior es el siguiente en el arreglo; `offset` es el segundo. En una
/// hoja, `offset` es la primera primitiva y `count` cuántas.
#[derive(Debug, Clone, Copy)]
struct Node {
    bounds: Aabb,
    offset: u32,
    count: u32,
}

/// Una BVH sobre cajas: guarda los nodos y el orden en que quedaron las
/// primitivas (las de cada hoja, contiguas).
#[derive(Debug, Clone)]
pub struct Bvh {
    nodes: Vec<Node>,
    /// `order[i]`: qué caja de la entrada está en la posición `i`.
    pub order: Vec<u32>,
}

struct Builder<'a> {
    boxes: &'a [Aabb],
    centroids: Vec<Vector3>,
    nodes: Vec<Node>,
}

impl Bvh {
    /// La BVH de esas cajas (todas finitas). Tiempo `O(n log n)`: cada nivel
    /// reparte en cubetas y parte en su lugar; memoria `n` índices más a lo
    /// sumo `2n − 1` nodos de 56 bytes.
    pub fn build(boxes: &[Aabb]) -> Bvh {
        let mut order: Vec<u32> = (0..boxes.len() as u32).collect();
        let mut b = Builder {
            boxes,
            centroids: boxes.iter().map(Aabb::centroid).collect(),
            nodes: Vec::with_capacity(2 * boxes.len().max(1)),
        };
        if !boxes.is_empty() {
            b.node(&mut order, 0, 0);
        }
        Bvh {
            nodes: b.nodes,
            order,
        }
    }

    /// Cuántos nodos tiene.
    pub fn node_count(&self) -> usize {
        self.nodes.len()
    }

    /// Los bytes que ocupa (nodos e índices).
    pub fn memory_bytes(&self) -> usize {
        self.nodes.len() * std::mem::size_of::<Node>() + self.order.len() * 4
    }

    /// El recorrido para el más cercano: de adelante hacia atrás (en cada
    /// nodo interior se baja primero al hijo que el rayo toca antes) y con
    /// salida temprana (un nodo que empieza más lejos que el mejor choque
    /// no se abre). `test(i)` prueba la primitiva en la posición `i` y
    /// devuelve la distancia del mejor choque hasta ahora.
    #[inline]
    pub fn closest(&self, ray: &Ray, mut best: f64, mut test: impl FnMut(usize) -> f64) {
        let Some(root) = self.nodes.first() else {
            return;
        };
        let inv = inverse(ray);
        let o = ray.origin;
        if root.bounds.entry(o, inv, best).is_none() {
            return;
        }
        let mut stack = [(0u32, 0.0f64); STACK];
        let mut top = 0;
        let mut at = 0usize;
        loop {
            let node = &self.nodes[at];
            if node.count > 0 {
                let start = node.offset as usize;
                for i in start..start + node.count as usize {
                    best = test(i);
                }
            } else {
                let (a, b) = (at + 1, node.offset as usize);
                let ea = self.nodes[a].bounds.entry(o, inv, best);
                let eb = self.nodes[b].bounds.entry(o, inv, best);
                match (ea, eb) {
                    (Some(ta), Some(tb)) => {
                        let (near, far, t_far) = if ta <= tb { (a, b, tb) } else { (b, a, ta) };
                        stack[top] = (far as u32, t_far);
                        top += 1;
                        at = near;
                        continue;
                    }
                    (Some(_), None) => {
                        at = a;
                        continue;
                    }
                    (None, Some(_)) => {
                        at = b;
                        continue;
                    }
                    (None, None) => {}
                }
            }
            // El siguiente de la pila, si todavía puede tener algo más cerca.
            loop {
                if top == 0 {
                    return;
                }
                top -= 1;
                let (next, entry) = stack[top];
                if entry <= best {
                    at = next as usize;
                    break;
                }
            }
        }
    }

    /// El recorrido para las sombras: cualquier orden, cada hoja que el rayo
    /// cruza antes de `ray.distance`; `test(i)` devuelve `false` para
    /// detenerse (el primer bloqueador opaco basta).
    #[inline]
    pub fn any(&self, ray: &Ray, mut test: impl FnMut(usize) -> bool) {
        if self.nodes.is_empty() {
            return;
        }
        let inv = inverse(ray);
        let (o, t_max) = (ray.origin, ray.distance);
        let mut stack = [0u32; STACK];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let at = stack[top] as usize;
            let node = &self.nodes[at];
            if node.bounds.entry(o, inv, t_max).is_none() {
                continue;
            }
            if node.count > 0 {
                let start = node.offset as usize;
                for i in start..start + node.count as usize {
                    if !test(i) {
                        return;
                    }
                }
            } else {
                stack[top] = node.offset;
                stack[top + 1] = at as u32 + 1;
                top += 2;
            }
        }
    }
}

impl Builder<'_> {
    /// Construye el subárbol de las primitivas `items` y devuelve su nodo.
    /// `first` es la posición de `items[0]` en el orden final.
    fn node(&mut self, items: &mut [u32], first: usize, depth: usize) -> usize {
        let at = self.nodes.len();
        let bounds = items
            .iter()
            .fold(Aabb::EMPTY, |b, &i| b.union(self.boxes[i as usize]));
        self.nodes.push(Node {
            bounds,
            offset: first as u32,
            count: items.len() as u32,
        });
        let n = items.len();
        if n <= 1 {
            return at;
        }
        let split = if depth < MEDIAN_DEPTH {
            self.sah_split(items, &bounds)
        } else {
            None
        };
        let mid = match split {
            Some(mid) => mid,
            None if n <= MAX_LEAF => return at,
            None => self.median_split(items),
        };
        let (left, right) = items.split_at_mut(mid);
        self.node(left, first, depth + 1);
        let second = self.node(right, first + mid, depth + 1);
        self.nodes[at].offset = second as u32;
        self.nodes[at].count = 0;
        at
    }

    /// El mejor corte por cubetas en los tres ejes (Wald 2007): se cuentan
    /// las primitivas de cada cubeta por su centro y se barre de izquierda
    /// a derecha y de derecha a izquierda sumando cajas. Parte `items` en su
    /// lugar y devuelve cuántas quedan a la izquierda, o `None` si hacer una
    /// hoja cuesta menos (o nada separa los centros).
    fn sah_split(&self, items: &mut [u32], bounds: &Aabb) -> Option<usize> {
        let cb = items
            .iter()
            .fold(Aabb::EMPTY, |b, &i| b.grow(self.centroids[i as usize]));
        let area = bounds.half_area();
        if !(area > 0.0 && area.is_finite()) {
            return None;
        }
        let n = items.len();
        let leaf_cost = n as f64;
        let mut best: Option<(f64, usize, usize, f64, f64)> = None;
        for k in 0..3 {
            let (lo, hi) = (axis(cb.lo, k), axis(cb.hi, k));
            let extent = hi - lo;
            if !(extent > 0.0 && extent.is_finite()) {
                continue;
            }
            let scale = BINS as f64 / extent;
            let mut count = [0usize; BINS];
            let mut boxes = [Aabb::EMPTY; BINS];
            for &i in items.iter() {
                let c = axis(self.centroids[i as usize], k);
                let bin = (((c - lo) * scale) as usize).min(BINS - 1);
                count[bin] += 1;
                boxes[bin] = boxes[bin].union(self.boxes[i as usize]);
            }
            let mut right_area = [0.0; BINS];
            let (mut acc, mut box_acc) = (0, Aabb::EMPTY);
            for b in (1..BINS).rev() {
                acc += count[b];
                box_acc = box_acc.union(boxes[b]);
                right_area[b] = box_acc.half_area() * acc as f64;
            }
            let (mut acc, mut box_acc) = (0, Aabb::EMPTY);
            for b in 0..BINS - 1 {
                acc += count[b];
                box_acc = box_acc.union(boxes[b]);
                if acc == 0 || acc == n {
                    continue;
                }
                let cost =
                    TRAVERSAL_COST + (box_acc.half_area() * acc as f64 + right_area[b + 1]) / area;
                if cost.is_finite() && best.is_none_or(|(c, ..)| cost < c) {
                    best = Some((cost, k, b, lo, scale));
                }
            }
        }
        let (cost, k, b, lo, scale) = best?;
        if cost >= leaf_cost && n <= MAX_LEAF {
            return None;
        }
        let in_left = |i: &u32| {
            let c = axis(self.centroids[*i as usize], k);
            (((c - lo) * scale) as usize).min(BINS - 1) <= b
        };
        let mut mid = 0;
        for j in 0..n {
            if in_left(&items[j]) {
                items.swap(j, mid);
                mid += 1;
            }
        }
        (mid > 0 && mid < n).then_some(mid)
    }

    /// Parte por la mitad del número de primitivas, por su centro en el eje
    /// más largo: siempre progresa, aunque los centros coincidan o no sean
    /// números.
    fn median_split(&self, items: &mut [u32]) -> usize {
        let cb = items
            .iter()
            .fold(Aabb::EMPTY, |b, &i| b.grow(self.centroids[i as usize]));
        let d = cb.hi - cb.lo;
        let k = if d.x >= d.y && d.x >= d.z {
            0
        } else if d.y >= d.z {
            1
        } else {
            2
        };
        let mid = items.len() / 2;
        items.select_nth_unstable_by(mid, |&a, &b| {
            axis(self.centroids[a as usize], k).total_cmp(&axis(self.centroids[b as usize], k))
        });
        mid
    }
}
