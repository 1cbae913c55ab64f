//! La jerarquía de volúmenes envolventes (BVH) con SAH por cubetas
//! (Wald 2007), aplanada para recorrerla sin recursión.

use practica5_trazado::Ray;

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
/// Desde cuántas primitivas un subárbol se construye repartido entre los
/// hilos de rayon (sus dos mitades a la vez, y las cubetas de los tres ejes
/// a la vez); los más chicos se construyen enteros en un hilo. El árbol es
/// el mismo con cualquier número de hilos.
const PARALLEL_ITEMS: usize = 1 << 14;

/// Un nodo del árbol de construcción (48 + 8 bytes). El primer hijo de un
/// nodo interior es el siguiente en el arreglo; `offset` es el segundo. En
/// una hoja, `offset` es la primera primitiva y `count` cuántas. Al terminar
/// se convierte en [`Pair`]s, la forma en que se recorre.
#[derive(Debug, Clone, Copy)]
struct Node {
    bounds: Aabb,
    offset: u32,
    count: u32,
}

/// Un nodo interior tal como se recorre: las cajas de sus **dos hijos**
/// juntas, eje por eje (`lo[k][c]` es el mínimo del hijo `c` en el eje `k`),
/// para probar las dos con las mismas instrucciones (el compilador las
/// vectoriza de dos en dos). Un hijo con `count[c] > 0` es una hoja con las
/// primitivas `first[c]..first[c] + count[c]`; si no, es el nodo interior
/// `first[c]` (112 bytes por nodo interior).
#[derive(Debug, Clone, Copy)]
struct Pair {
    lo: [[f64; 2]; 3],
    hi: [[f64; 2]; 3],
    first: [u32; 2],
    count: [u32; 2],
}

impl Pair {
    /// La distancia a la que el rayo entra en cada hijo, si lo toca antes de
    /// `t_max`: la prueba de losas de [`Aabb::entry`], con sus mismas
    /// comparaciones (un NaN no recorta el intervalo).
    #[inline(always)]
    fn entries(&self, o: [f64; 3], inv: [f64; 3], t_max: f64) -> [Option<f64>; 2] {
        let mut near = [0.0f64; 2];
        let mut far = [t_max; 2];
        for k in 0..3 {
            for c in 0..2 {
                let a = (self.lo[k][c] - o[k]) * inv[k];
                let b = (self.hi[k][c] - o[k]) * inv[k];
                let (a, b) = if a > b { (b, a) } else { (a, b) };
                near[c] = if a > near[c] { a } else { near[c] };
                far[c] = if b < far[c] { b } else { far[c] };
            }
        }
        [0, 1].map(|c| (near[c] <= far[c]).then_some(near[c]))
    }
}

/// Una BVH sobre cajas: guarda los nodos y el orden en que quedaron las
/// primitivas (las de cada hoja, contiguas).
#[derive(Debug, Clone)]
pub struct Bvh {
    /// Los nodos interiores; el 0 es la raíz (si la raíz no es una hoja).
    pairs: Vec<Pair>,
    /// La caja de la raíz.
    root: Aabb,
    /// Si la raíz es una hoja: sus primitivas (todas).
    root_leaf: Option<u32>,
    /// `order[i]`: qué caja de la entrada está en la posición `i`.
    pub order: Vec<u32>,
}

/// Una primitiva mientras se construye: su caja junto a su número, para
/// que cada nivel recorra y parta las cajas en orden en la memoria (y no
/// salte de un índice a otra parte del arreglo de cajas).
#[derive(Debug, Clone, Copy)]
struct Item {
    bounds: Aabb,
    index: u32,
}

impl Item {
    /// El centro de su caja en el eje `k` (el mismo número que da
    /// [`Aabb::centroid`]).
    #[inline]
    fn center(&self, k: usize) -> f64 {
        axis(self.bounds.lo, k) * 0.5 + axis(self.bounds.hi, k) * 0.5
    }
}

struct Builder {
    nodes: Vec<Node>,
}

/// Las cubetas de un eje: cuántas primitivas tienen su centro en cada una
/// y la caja de todas ellas.
struct Bins {
    lo: f64,
    scale: f64,
    count: [usize; BINS],
    boxes: [Aabb; BINS],
}

impl Bins {
    /// Las cubetas vacías del eje `k` de la caja de centros `cb`, o `None`
    /// si los centros no se separan en ese eje.
    fn new(cb: &Aabb, k: usize) -> Option<Bins> {
        let (lo, hi) = (axis(cb.lo, k), axis(cb.hi, k));
        let extent = hi - lo;
        if !(extent > 0.0 && extent.is_finite()) {
            return None;
        }
        Some(Bins {
            lo,
            scale: BINS as f64 / extent,
            count: [0; BINS],
            boxes: [Aabb::EMPTY; BINS],
        })
    }

    /// Añade la primitiva de centro `c` (en este eje) y caja `bounds`.
    #[inline(always)]
    fn add(&mut self, c: f64, bounds: Aabb) {
        let bin = (((c - self.lo) * self.scale) as usize).min(BINS - 1);
        self.count[bin] += 1;
        self.boxes[bin] = self.boxes[bin].union(bounds);
    }

    /// El mejor corte entre cubetas de las `n` primitivas (de caja de
    /// media área `area`): su costo, la última cubeta de la izquierda, el
    /// inicio del eje y la escala; en un empate, la primera cubeta.
    fn best(&self, n: usize, area: f64) -> Option<(f64, usize, f64, f64)> {
        let (count, boxes) = (&self.count, &self.boxes);
        // Una cubeta vacía no cambia las sumas: se salta (cortar después de
        // ella cuesta lo mismo que cortar antes, y gana el primer corte).
        let mut right_area = [0.0; BINS];
        let (mut acc, mut box_acc, mut last) = (0, Aabb::EMPTY, 0.0);
        for b in (1..BINS).rev() {
            if count[b] > 0 {
                acc += count[b];
                box_acc = box_acc.union(boxes[b]);
                last = box_acc.half_area() * acc as f64;
            }
            right_area[b] = last;
        }
        let mut best: Option<(f64, usize, f64, f64)> = None;
        let (mut acc, mut box_acc) = (0, Aabb::EMPTY);
        for b in 0..BINS - 1 {
            if count[b] == 0 {
                continue;
            }
            acc += count[b];
            box_acc = box_acc.union(boxes[b]);
            if acc == 0 || acc == n {
                continue;
            }
            let cost =
                TRAVERSAL_COST + (box_acc.half_area() * acc as f64 + right_area[b + 1]) / area;
            if cost.is_finite() && best.is_none_or(|(c, ..)| cost < c) {
                best = Some((cost, b, self.lo, self.scale));
            }
        }
        best
    }
}

/// Un subárbol construido en su propio hilo: sus nodos, con los índices de
/// nodo (el `offset` de un nodo interior) contados desde su primer nodo;
/// `shift` es el número de su primer nodo en el preorden del árbol entero.
struct Segment {
    nodes: Vec<Node>,
    shift: u32,
}

impl Bvh {
    /// La BVH de esas cajas (todas finitas). Tiempo `O(n log n)`: cada nivel
    /// reparte en cubetas y parte en su lugar; memoria `n` índices más a lo
    /// sumo `2n − 1` nodos de 56 bytes.
    pub fn build(boxes: &[Aabb]) -> Bvh {
        Bvh::build_owned(boxes.to_vec())
    }

    /// [`Bvh::build`] sobre cajas que ya no se necesitan: su memoria se
    /// libera en cuanto se copian a las del árbol (con una malla grande, son
    /// decenas de MB menos en el pico de la construcción).
    pub fn build_owned(boxes: Vec<Aabb>) -> Bvh {
        let mut items: Vec<Item> = (0..boxes.len() as u32)
            .zip(boxes)
            .map(|(index, bounds)| Item { bounds, index })
            .collect();
        if !items.is_empty() {
            // Los subárboles que se construyeron aparte se convierten en
            // pares cada uno en su lugar (antes se sueltan las cajas: sólo
            // queda su orden).
            let (segments, _) = Builder::par_node(&mut items, 0, 0);
            let order = items.iter().map(|it| it.index).collect();
            drop(items);
            return Bvh::from_segments(segments, order);
        }
        Bvh::from_nodes(Vec::new(), Vec::new())
    }

    /// La BVH ya aplanada de los nodos del árbol de construcción.
    fn from_nodes(nodes: Vec<Node>, order: Vec<u32>) -> Bvh {
        let root = nodes.first().map_or(Aabb::EMPTY, |n| n.bounds);
        let root_leaf = match nodes.first() {
            Some(n) if n.count > 0 => Some(n.count),
            Some(_) => None,
            None => Some(0),
        };
        let mut pairs = Vec::new();
        if root_leaf.is_none() {
            pairs = vec![Pair::ZERO; nodes.len() / 2];
            pair_up(&nodes, 0, &mut pairs, &mut 0, 0);
        }
        Bvh {
            pairs,
            root,
            root_leaf,
            order,
        }
    }

    /// La BVH aplanada a partir de los pedazos en que se construyó (los de
    /// [`Builder::par_node`], en preorden; `shift` es el número de su primer
    /// nodo), sin pegarlos antes en un arreglo: los mismos pares que
    /// [`Bvh::from_nodes`] con los nodos pegados. Los pares de un nodo
    /// interior van en el preorden de los nodos interiores, así que los de
    /// cada pedazo ocupan un tramo seguido y cada pedazo escribe el suyo en
    /// los hilos de rayon. Un pedazo de un solo nodo interior es la cabeza
    /// de dos pedazos que vienen después; cualquier otro es un subárbol
    /// entero.
    fn from_segments(mut segments: Vec<Segment>, order: Vec<u32>) -> Bvh {
        use rayon::prelude::*;
        if segments.len() == 1 {
            return Bvh::from_nodes(segments.pop().map(|s| s.nodes).unwrap_or_default(), order);
        }
        // El primer par de cada pedazo: los nodos interiores de los de antes.
        let interior: Vec<usize> = segments
            .iter()
            .map(|s| s.nodes.iter().filter(|n| n.count == 0).count())
            .collect();
        let mut first_pair = Vec::with_capacity(segments.len());
        let mut total = 0;
        for &count in &interior {
            first_pair.push(total as u32);
            total += count;
        }
        // La raíz de un pedazo por el número de su primer nodo: su nodo y,
        // si es interior, su par.
        let root_at = |g: u32| {
            let k = segments.partition_point(|s| s.shift <= g) - 1;
            debug_assert_eq!(segments[k].shift, g);
            (segments[k].nodes[0], first_pair[k])
        };
        let mut pairs = Vec::with_capacity(total);
        pairs.par_extend(rayon::iter::repeat_n(Pair::ZERO, total));
        let mut slices = Vec::with_capacity(segments.len());
        let mut rest = &mut pairs[..];
        for &count in &interior {
            let (mine, after) = rest.split_at_mut(count);
            slices.push(mine);
            rest = after;
        }
        segments
            .par_iter()
            .zip(&first_pair)
            .zip(slices)
            .for_each(|((segment, &base), out)| match segment.nodes[..] {
                [head] if head.count == 0 => {
                    let children = [segment.shift + 1, segment.shift + head.offset].map(root_at);
                    out[0] = Pair::of(children);
                }
                _ if out.is_empty() => {}
                _ => {
                    pair_up(&segment.nodes, 0, out, &mut 0, base);
                }
            });
        let root = segments[0].nodes[0];
        Bvh {
            pairs,
            root: root.bounds,
            root_leaf: None,
            order,
        }
    }

    /// Cuántos nodos tiene (interiores y hojas).
    pub fn node_count(&self) -> usize {
        2 * self.pairs.len() + 1
    }

    /// Los bytes que ocupa (nodos e índices).
    pub fn memory_bytes(&self) -> usize {
        self.pairs.len() * std::mem::size_of::<Pair>() + self.order.len() * 4
    }

    /// El recorrido para el más cercano: de adelante hacia atrás (en cada
    /// nodo interior se baja primero al hijo que el rayo toca antes) y con
    /// salida temprana (un nodo que empieza más lejos que el mejor choque
    /// no se abre). `test(i)` prueba la primitiva en la posición `i` y
    /// devuelve la distancia del mejor choque hasta ahora.
    #[inline]
    pub fn closest(&self, ray: &Ray, mut best: f64, mut test: impl FnMut(usize) -> f64) {
        let inv = inverse(ray);
        let o = ray.origin;
        if self.root.entry(o, inv, best).is_none() {
            return;
        }
        if let Some(count) = self.root_leaf {
            for i in 0..count as usize {
                test(i);
            }
            return;
        }
        let (o, inv) = ([o.x, o.y, o.z], [inv.x, inv.y, inv.z]);
        // La pila guarda (primero, cuántas, entrada): `cuántas` 0 es un nodo
        // interior; si no, una hoja.
        let mut stack = [(0u32, 0u32, 0.0f64); STACK];
        let mut top = 0;
        let mut current = (0u32, 0u32);
        loop {
            let (first, count) = current;
            if count > 0 {
                let start = first as usize;
                for i in start..start + count as usize {
                    best = test(i);
                }
            } else {
                let node = &self.pairs[first as usize];
                let child = |c: usize| (node.first[c], node.count[c]);
                match node.entries(o, inv, best) {
                    [Some(ta), Some(tb)] => {
                        let (near, far, t_far) = if tb < ta { (1, 0, ta) } else { (0, 1, tb) };
                        stack[top] = (node.first[far], node.count[far], t_far);
                        top += 1;
                        current = child(near);
                        continue;
                    }
                    [Some(_), None] => {
                        current = child(0);
                        continue;
                    }
                    [None, Some(_)] => {
                        current = child(1);
                        continue;
                    }
                    [None, None] => {}
                }
            }
            // El siguiente de la pila, si todavía puede tener algo más cerca.
            loop {
                if top == 0 {
                    return;
                }
                top -= 1;
                let (first, count, entry) = stack[top];
                if entry <= best {
                    current = (first, count);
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
        let inv = inverse(ray);
        let (o, t_max) = (ray.origin, ray.distance);
        if self.root.entry(o, inv, t_max).is_none() {
            return;
        }
        if let Some(count) = self.root_leaf {
            for i in 0..count as usize {
                if !test(i) {
                    return;
                }
            }
            return;
        }
        let (o, inv) = ([o.x, o.y, o.z], [inv.x, inv.y, inv.z]);
        let mut stack = [0u32; STACK];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.pairs[stack[top] as usize];
            let t = node.entries(o, inv, t_max);
            for (c, entry) in t.into_iter().enumerate() {
                if entry.is_none() {
                    continue;
                }
                if node.count[c] > 0 {
                    let start = node.first[c] as usize;
                    for i in start..start + node.count[c] as usize {
                        if !test(i) {
                            return;
                        }
                    }
                } else {
                    stack[top] = node.first[c];
                    top += 1;
                }
            }
        }
    }
}

impl Pair {
    /// Un par sin llenar.
    const ZERO: Pair = Pair {
        lo: [[0.0; 2]; 3],
        hi: [[0.0; 2]; 3],
        first: [0; 2],
        count: [0; 2],
    };

    /// El par de dos hijos: cada uno, su nodo del árbol de construcción y
    /// el número de su par (si es interior).
    fn of(children: [(Node, u32); 2]) -> Pair {
        let (first, count) = (
            children.map(|(n, p)| if n.count > 0 { n.offset } else { p }),
            children.map(|(n, _)| n.count),
        );
        Pair {
            lo: [0, 1, 2].map(|k| children.map(|(n, _)| axis(n.bounds.lo, k))),
            hi: [0, 1, 2].map(|k| children.map(|(n, _)| axis(n.bounds.hi, k))),
            first,
            count,
        }
    }
}

/// Convierte el nodo interior `at` de `nodes` (y los que cuelgan de él) en
/// [`Pair`]s, en preorden, a partir de `out[*next]`, y devuelve su número:
/// `base` más su lugar en `out`.
fn pair_up(nodes: &[Node], at: usize, out: &mut [Pair], next: &mut usize, base: u32) -> u32 {
    let me = *next;
    *next += 1;
    let children = [at + 1, nodes[at].offset as usize];
    let numbers = children.map(|c| {
        if nodes[c].count > 0 {
            0
        } else {
            pair_up(nodes, c, out, next, base)
        }
    });
    out[me] = Pair::of([0, 1].map(|i| (nodes[children[i]], numbers[i])));
    base + me as u32
}

impl Builder {
    /// La caja de las primitivas `items` y dónde se parten (cuántas quedan
    /// a la izquierda), o `None` si son una hoja.
    fn split(items: &mut [Item], depth: usize) -> (Aabb, Option<usize>) {
        // La caja de las primitivas y la de sus centros, en una pasada.
        let (bounds, cb) = items.iter().fold((Aabb::EMPTY, Aabb::EMPTY), |(b, c), it| {
            (b.union(it.bounds), c.grow(it.bounds.centroid()))
        });
        let n = items.len();
        if n <= 1 {
            return (bounds, None);
        }
        let split = if depth < MEDIAN_DEPTH {
            Self::sah_split(items, &bounds, &cb)
        } else {
            None
        };
        let mid = match split {
            Some(mid) => Some(mid),
            None if n <= MAX_LEAF => None,
            None => Some(Self::median_split(items, &cb)),
        };
        (bounds, mid)
    }

    /// Como [`Builder::node`], con las dos mitades de un subárbol grande
    /// construidas a la vez en hilos de rayon: los mismos nodos en el mismo
    /// orden, en pedazos ([`Segment`]), y cuántos nodos son en total.
    fn par_node(items: &mut [Item], first: usize, depth: usize) -> (Vec<Segment>, usize) {
        if items.len() < PARALLEL_ITEMS {
            let mut b = Builder {
                nodes: Vec::with_capacity(2 * items.len()),
            };
            b.node(items, first, depth);
            let total = b.nodes.len();
            return (
                vec![Segment {
                    nodes: b.nodes,
                    shift: 0,
                }],
                total,
            );
        }
        let (bounds, mid) = Self::split(items, depth);
        let Some(mid) = mid else {
            let leaf = Node {
                bounds,
                offset: first as u32,
                count: items.len() as u32,
            };
            return (
                vec![Segment {
                    nodes: vec![leaf],
                    shift: 0,
                }],
                1,
            );
        };
        let (left, right) = items.split_at_mut(mid);
        let ((mut l, l_total), (mut r, r_total)) = rayon::join(
            || Self::par_node(left, first, depth + 1),
            || Self::par_node(right, first + mid, depth + 1),
        );
        // El nodo va primero, luego todo el subárbol izquierdo y luego el
        // derecho, como en el recorrido en preorden de `node`.
        l.iter_mut().for_each(|s| s.shift += 1);
        r.iter_mut().for_each(|s| s.shift += 1 + l_total as u32);
        let head = Node {
            bounds,
            offset: (1 + l_total) as u32,
            count: 0,
        };
        let mut segments = Vec::with_capacity(1 + l.len() + r.len());
        segments.push(Segment {
            nodes: vec![head],
            shift: 0,
        });
        segments.extend(l);
        segments.extend(r);
        (segments, 1 + l_total + r_total)
    }

    /// Construye el subárbol de las primitivas `items` y devuelve su nodo.
    /// `first` es la posición de `items[0]` en el orden final.
    fn node(&mut self, items: &mut [Item], first: usize, depth: usize) -> usize {
        let at = self.nodes.len();
        let (bounds, mid) = Self::split(items, depth);
        self.nodes.push(Node {
            bounds,
            offset: first as u32,
            count: items.len() as u32,
        });
        let Some(mid) = mid else {
            return at;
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
    /// hoja cuesta menos (o nada separa los centros). `cb` es la caja de
    /// sus centros.
    fn sah_split(items: &mut [Item], bounds: &Aabb, cb: &Aabb) -> Option<usize> {
        let area = bounds.half_area();
        if !(area > 0.0 && area.is_finite()) {
            return None;
        }
        let n = items.len();
        let leaf_cost = n as f64;
        let items_ref: &[Item] = items;
        let on = |k: usize| Self::axis_split(items_ref, cb, area, k);
        // Con muchas primitivas, los tres ejes a la vez (cada uno da lo
        // mismo que solo: el corte es el mismo con cualquier número de hilos).
        let per_axis = if n >= PARALLEL_ITEMS {
            let (x, (y, z)) = rayon::join(|| on(0), || rayon::join(|| on(1), || on(2)));
            [x, y, z]
        } else {
            [on(0), on(1), on(2)]
        };
        // El más barato; en un empate, el primer eje, como al barrerlos en
        // orden.
        let mut best: Option<(f64, usize, usize, f64, f64)> = None;
        for (k, candidate) in per_axis.into_iter().enumerate() {
            if let Some((cost, b, lo, scale)) = candidate {
                if best.is_none_or(|(c, ..)| cost < c) {
                    best = Some((cost, k, b, lo, scale));
                }
            }
        }
        let (cost, k, b, lo, scale) = best?;
        if cost >= leaf_cost && n <= MAX_LEAF {
            return None;
        }
        let in_left = |it: &Item| {
            let c = it.center(k);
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

    /// El mejor corte por cubetas en el eje `k` de la caja de centros `cb`:
    /// su costo, la última cubeta de la izquierda, el inicio del eje y la
    /// escala de las cubetas; en un empate, la primera cubeta.
    fn axis_split(
        items: &[Item],
        cb: &Aabb,
        area: f64,
        k: usize,
    ) -> Option<(f64, usize, f64, f64)> {
        let mut bins = Bins::new(cb, k)?;
        for it in items {
            bins.add(it.center(k), it.bounds);
        }
        bins.best(items.len(), area)
    }

    /// Parte por la mitad del número de primitivas, por su centro en el eje
    /// más largo (`cb` es la caja de los centros): siempre progresa, aunque
    /// los centros coincidan o no sean números.
    fn median_split(items: &mut [Item], cb: &Aabb) -> usize {
        let d = cb.hi - cb.lo;
        let k = if d.x >= d.y && d.x >= d.z {
            0
        } else if d.y >= d.z {
            1
        } else {
            2
        };
        let mid = items.len() / 2;
        items.select_nth_unstable_by(mid, |a, b| a.center(k).total_cmp(&b.center(k)));
        mid
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use practica1_vector::Vector3;

    /// La BVH construida toda en un hilo, nodo tras nodo (`Builder::node`).
    fn sequential(boxes: &[Aabb]) -> Bvh {
        let mut items: Vec<Item> = (0..boxes.len() as u32)
            .zip(boxes)
            .map(|(index, &bounds)| Item { bounds, index })
            .collect();
        let mut b = Builder { nodes: Vec::new() };
        b.node(&mut items, 0, 0);
        Bvh::from_nodes(b.nodes, items.iter().map(|it| it.index).collect())
    }

    /// Construida en varios hilos, la BVH es la misma que en uno: los
    /// mismos nodos, en el mismo orden, y el mismo orden de primitivas (con
    /// cajas de sobra para que se reparta: 3 × `PARALLEL_ITEMS`).
    #[test]
    fn la_construccion_en_paralelo_da_el_mismo_arbol() {
        let mut state = 0x2545_f491_4f6c_dd1du64;
        let mut next = || {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            (state >> 11) as f64 / (1u64 << 53) as f64
        };
        let boxes: Vec<Aabb> = (0..3 * PARALLEL_ITEMS)
            .map(|i| {
                // Un racimo denso y unas cajas repetidas: cortes desiguales
                // y centros iguales, también.
                let p = if i % 5 == 0 {
                    Vector3::new(0.5, 0.5, 0.5)
                } else {
                    Vector3::new(next(), next() * next(), next() * 4.0)
                };
                let r = Vector3::new(next(), next(), next()) * 0.01;
                Aabb {
                    lo: p - r,
                    hi: p + r,
                }
            })
            .collect();
        let one = sequential(&boxes);
        let pool = rayon::ThreadPoolBuilder::new()
            .num_threads(4)
            .build()
            .unwrap();
        let many = pool.install(|| Bvh::build(&boxes));
        assert_eq!(format!("{one:?}"), format!("{many:?}"));
        assert!(one.node_count() > 3 * PARALLEL_ITEMS / MAX_LEAF);
    }
}
