//! La malla de triángulos en representación cara-vértice (FV, *Face-Vertex*):
//! una lista de vértices y una lista de triángulos que guardan índices.

use std::fmt;

use practica1_vector::Vector3;
use practica5_trazado::{Hit, Ray};

use crate::TriangleHit;
use crate::triangle::watertight;

/// Una malla: los vértices una sola vez y cada triángulo como tres índices
/// a ellos (la representación de «vértices compartidos» de la tesis,
/// Figura 4.1.10). Es un solo objeto de la escena, con un material.
#[derive(Clone, PartialEq)]
pub struct Mesh {
    /// Índice de su material.
    pub material: usize,
    /// Las posiciones de los vértices.
    pub positions: Vec<Vector3>,
    /// Los triángulos: índices a `positions`, en sentido contrario a las
    /// manecillas del reloj vistos desde fuera.
    pub triangles: Vec<[u32; 3]>,
    /// La normal de cada vértice para el sombreado suave (las del OBJ, o el
    /// «plano promedio» con `smooth`); vacía: sombreado plano.
    pub normals: Vec<Vector3>,
    /// Las coordenadas de textura de cada vértice (las `vt` del OBJ); vacía
    /// si el archivo no las tiene.
    pub texcoords: Vec<[f64; 2]>,
    /// La normal de cada cara (cero si el triángulo no tiene área).
    pub face_normals: Vec<Vector3>,
    /// La caja que contiene todos los vértices: `(mínimo, máximo)`.
    pub bounds: (Vector3, Vector3),
}

impl fmt::Debug for Mesh {
    /// Una malla tiene miles de vértices: sólo se cuentan.
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "Mesh {{ material: {}, vértices: {}, triángulos: {}, normales: {}, uv: {} }}",
            self.material,
            self.positions.len(),
            self.triangles.len(),
            self.normals.len(),
            self.texcoords.len()
        )
    }
}

// ANCHOR: vertex_normals
/// Las normales de los vértices por el «plano promedio» de la tesis: la de
/// cada vértice es el promedio (normalizado) de las normales de los
/// triángulos que lo usan. Un vértice que sólo usan triángulos sin área
/// toma la normal cero (se sombrea con la de la cara).
pub fn vertex_normals(vertices: usize, triangles: &[[u32; 3]], faces: &[Vector3]) -> Vec<Vector3> {
    let mut sum = vec![Vector3::ZERO; vertices];
    for (triangle, face) in triangles.iter().zip(faces) {
        for &i in triangle {
            sum[i as usize] = sum[i as usize] + *face;
        }
    }
    sum.into_iter()
        .map(|n| n.try_normalize().unwrap_or(Vector3::ZERO))
        .collect()
}
// ANCHOR_END: vertex_normals

/// El punto de sombra de Hanika («Hacking the shadow terminator», *Ray
/// Tracing Gems II*, 2021, cap. 4) para el punto `p` de un triángulo de
/// vértices `vertices`, normales de vértice `normals` (del lado de quien
/// mira) y baricéntricas `weights`: cada vértice aporta `p − pᵢ`, y si `p`
/// queda bajo el plano tangente de ese vértice (`(p − pᵢ)·nᵢ < 0`), lo sube
/// hasta él; el punto es `p` más el promedio baricéntrico de esos vectores.
/// En una superficie convexa queda encima del triángulo plano, cerca de la
/// superficie curva que las normales describen; en una cóncava no se mueve.
/// `None` si el resultado no es un número.
pub fn terminator_point(
    p: Vector3,
    vertices: [Vector3; 3],
    normals: [Vector3; 3],
    weights: [f64; 3],
) -> Option<Vector3> {
    let mut shifted = p;
    for ((v, n), w) in vertices.into_iter().zip(normals).zip(weights) {
        let to_p = p - v;
        let below = to_p.dot(n).min(0.0);
        shifted = shifted + (to_p - n * below) * w;
    }
    shifted.is_finite().then_some(shifted)
}

/// La caja más chica que contiene los puntos: `(mínimo, máximo)` por eje.
pub fn bounds(points: &[Vector3]) -> (Vector3, Vector3) {
    let far = f64::INFINITY;
    let each = |f: fn(f64, f64) -> f64, start: f64| {
        points
            .iter()
            .fold(Vector3::new(start, start, start), |acc, p| {
                Vector3::new(f(acc.x, p.x), f(acc.y, p.y), f(acc.z, p.z))
            })
    };
    (each(f64::min, far), each(f64::max, -far))
}

/// La normal de la cara de vértices `a`, `b`, `c`; cero si no tiene área.
pub fn face_normal(a: Vector3, b: Vector3, c: Vector3) -> Vector3 {
    (b - a)
        .cross(c - a)
        .try_normalize()
        .unwrap_or(Vector3::ZERO)
}

/// Cuánto debe mirar hacia el ojo, como mínimo, una normal de sombreado:
/// el coseno del ángulo con la dirección hacia el ojo.
const MIN_FACING: f64 = 0.02;

/// La normal interpolada `n`, corregida para que el sombreado no vea una
/// cara que el rayo no ve: del mismo lado que la normal de la cara `face`
/// (en una malla con caras de orientación contraria a la de sus vecinas,
/// las normales de los vértices apuntan al otro lado), y doblada hacia la
/// cara lo justo para que mire al ojo (`direction` es la del rayo). Sin la
/// corrección, un punto cuya normal interpolada da la espalda al ojo se
/// ilumina con las luces del otro lado y su rayo de sombra sale del lado
/// del ojo: choca con la propia malla y el píxel queda negro.
fn facing_the_eye(n: Vector3, face: Vector3, direction: Vector3) -> Vector3 {
    let n = if n.dot(face) < 0.0 { -n } else { n };
    // Del lado que ve el rayo: así piensa `facing_normal` (Práctica VII).
    let (n, g) = if face.dot(direction) > 0.0 {
        (-n, -face)
    } else {
        (n, face)
    };
    let view = -direction;
    let (nv, gv) = (n.dot(view), g.dot(view));
    let bent = if nv >= MIN_FACING || gv <= nv {
        n
    } else {
        // (1 − α)·n + α·g mira al ojo con coseno MIN_FACING (o con el de la
        // cara, si la cara misma es más rasante).
        let alpha = ((MIN_FACING.min(gv) - nv) / (gv - nv)).clamp(0.0, 1.0);
        (n * (1.0 - alpha) + g * alpha).try_normalize().unwrap_or(g)
    };
    // De vuelta a la orientación de la cara.
    if face.dot(direction) > 0.0 {
        -bent
    } else {
        bent
    }
}

impl Mesh {
    /// La malla de esos vértices y triángulos (los índices ya revisados),
    /// con normales de cara y caja; `normals` y `texcoords` pueden venir
    /// vacías.
    pub fn new(
        material: usize,
        positions: Vec<Vector3>,
        triangles: Vec<[u32; 3]>,
        normals: Vec<Vector3>,
        texcoords: Vec<[f64; 2]>,
    ) -> Mesh {
        use rayon::prelude::*;
        let face_normals = triangles
            .par_iter()
            .with_min_len(1 << 12)
            .map(|t| {
                let [a, b, c] = t.map(|i| positions[i as usize]);
                face_normal(a, b, c)
            })
            .collect();
        let bounds = bounds(&positions);
        Mesh {
            material,
            positions,
            triangles,
            normals,
            texcoords,
            face_normals,
            bounds,
        }
    }

    /// Cambia a sombreado suave con las normales del «plano promedio»
    /// ([`vertex_normals`]).
    pub fn smooth(&mut self) {
        self.normals = vertex_normals(self.positions.len(), &self.triangles, &self.face_normals);
    }

    /// `true` si el rayo puede tocar la caja de la malla antes de
    /// `ray.distance` (la prueba de las losas): si no, no hace falta
    /// probar ningún triángulo.
    ///
    /// La caja se agranda un poco hacia fuera (lo que el redondeo de la
    /// prueba estanca puede salirse de la caja exacta, como
    /// `Aabb::padded` del tema 4.4): sin eso, un rayo dirigido a un vértice
    /// sobre una cara de la caja se descartaba por un ulp.
    pub fn may_hit(&self, ray: &Ray) -> bool {
        let (lo, hi) = self.bounds;
        let size = (hi - lo).max_abs();
        let far = lo.max_abs().max(hi.max_abs());
        let pad = 1e-9 * size + 1e-12 * far + f64::MIN_POSITIVE;
        let pad = Vector3::new(pad, pad, pad);
        let (lo, hi) = (lo - pad, hi + pad);
        let (mut near, mut far) = (0.0f64, ray.distance);
        for (o, d, l, h) in [
            (ray.origin.x, ray.direction.x, lo.x, hi.x),
            (ray.origin.y, ray.direction.y, lo.y, hi.y),
            (ray.origin.z, ray.direction.z, lo.z, hi.z),
        ] {
            let inv = 1.0 / d;
            // Cuál cara es la de entrada lo dice el signo de `inv` (−0 da
            // −∞): así un NaN (0·∞, un rayo paralelo justo en la cara) queda
            // en una comparación que no descarta nada. (Ordenar `a` y `b`
            // después de calcularlos dejaba pasar el NaN al lado que sí
            // descarta: un rayo paralelo a una caja plana, justo en su borde,
            // no tocaba un vértice que la prueba estanca sí toca.)
            let (l, h) = if inv < 0.0 { (h, l) } else { (l, h) };
            let (a, b) = ((l - o) * inv, (h - o) * inv);
            near = if a > near { a } else { near };
            far = if b < far { b } else { far };
            if near > far {
                return false;
            }
        }
        true
    }

    /// Los vértices del triángulo `i`.
    pub fn vertices(&self, i: usize) -> [Vector3; 3] {
        self.triangles[i].map(|v| self.positions[v as usize])
    }

    // ANCHOR: mesh_closest
    /// El triángulo más cercano que toca el rayo, sin ninguna estructura:
    /// se prueban todos (con la prueba estanca), y cada uno sólo acepta lo
    /// que esté más cerca que el mejor hasta ahora. Devuelve su índice y
    /// el choque; actualiza `ray.distance`.
    pub fn closest(&self, ray: &mut Ray) -> Option<(usize, TriangleHit)> {
        let mut best = None;
        for i in 0..self.triangles.len() {
            let [a, b, c] = self.vertices(i);
            if let Some(hit) = watertight(a, b, c, ray) {
                ray.distance = hit.t;
                best = Some((i, hit));
            }
        }
        best
    }
    // ANCHOR_END: mesh_closest

    /// `true` si algún triángulo toca el rayo antes de `ray.distance`: para
    /// las sombras, que no necesitan el más cercano (se detiene en el
    /// primero).
    pub fn any_hit(&self, ray: &Ray) -> bool {
        self.may_hit(ray)
            && (0..self.triangles.len()).any(|i| {
                let [a, b, c] = self.vertices(i);
                watertight(a, b, c, ray).is_some()
            })
    }

    /// Lo que la superficie le da al sombreado en el choque `hit` con el
    /// triángulo `i` (el objeto `object` de la escena): la normal de la cara
    /// como normal geométrica (de ella salen los rayos secundarios), la
    /// interpolada como normal de sombreado si la malla es suave, y en `uv`
    /// las coordenadas de textura interpoladas o, sin ellas, las
    /// baricéntricas.
    pub fn hit(&self, ray: &Ray, i: usize, hit: TriangleHit, object: usize) -> Hit {
        let point = ray.point_at(hit.t);
        let normal = self.face_normals[i];
        let weights = [1.0 - hit.u - hit.v, hit.u, hit.v];
        let [a, b, c] = self.triangles[i].map(|v| v as usize);
        let mut result = Hit::new(hit.t, point, normal, object, self.material);
        if !self.normals.is_empty() {
            let n = self.normals[a] * weights[0]
                + self.normals[b] * weights[1]
                + self.normals[c] * weights[2];
            let n = n.try_normalize().unwrap_or(normal);
            result.shading_normal = facing_the_eye(n, normal, ray.direction);
            // Las sombras salen de la superficie curva (Hanika), con las
            // normales del lado que ve el rayo; el punto sólo se toma si
            // queda de ese lado del triángulo.
            let back = normal.dot(ray.direction) > 0.0;
            let side = if (n.dot(normal) < 0.0) != back {
                -1.0
            } else {
                1.0
            };
            let outside = if back { -normal } else { normal };
            let normals = [a, b, c].map(|v| self.normals[v] * side);
            result.shadow_point = terminator_point(point, self.vertices(i), normals, weights)
                .filter(|p| (*p - point).dot(outside) > 0.0)
                .unwrap_or(point);
        }
        result.uv = if self.texcoords.is_empty() {
            [hit.u, hit.v]
        } else {
            let (ta, tb, tc) = (self.texcoords[a], self.texcoords[b], self.texcoords[c]);
            [0, 1].map(|k| ta[k] * weights[0] + tb[k] * weights[1] + tc[k] * weights[2])
        };
        result
    }
}
