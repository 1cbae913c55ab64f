//! Las esferas de una escena chica en estructura de arreglos: el descarte
//! barato de la Práctica V (`surely_misses`: el rayo se aleja de una esfera
//! que no lo contiene, o el discriminante queda negativo por mucho más que
//! su error de redondeo) calculado para cuatro esferas a la vez, con las
//! mismas operaciones en el mismo orden, así que descarta exactamente las
//! mismas. Lo que no es esfera tiene centro NaN: nunca se descarta.

use tema4_estructuras::{Primitive, Ray, Shape};

/// Cuántas primitivas de la lista cubre el descarte (una máscara de 64 bits).
const MAX: usize = 64;

/// Los centros y radios al cuadrado, de cuatro en cuatro.
#[derive(Debug, Clone, Default)]
pub(crate) struct Spheres {
    cx: Vec<[f64; 4]>,
    cy: Vec<[f64; 4]>,
    cz: Vec<[f64; 4]>,
    r2: Vec<[f64; 4]>,
    /// Las que son esferas de verdad (las demás nunca se descartan).
    real: u64,
}

impl Spheres {
    /// Las esferas de las primeras 64 primitivas de `list`.
    pub(crate) fn new(list: &[Primitive]) -> Spheres {
        let mut s = Spheres::default();
        let n = list.len().min(MAX);
        for (i, p) in list[..n].iter().enumerate() {
            let (block, lane) = (i / 4, i % 4);
            if lane == 0 {
                s.cx.push([f64::NAN; 4]);
                s.cy.push([f64::NAN; 4]);
                s.cz.push([f64::NAN; 4]);
                s.r2.push([f64::NAN; 4]);
            }
            if let Shape::Sphere(sp) = p.shape {
                s.cx[block][lane] = sp.center.x;
                s.cy[block][lane] = sp.center.y;
                s.cz[block][lane] = sp.center.z;
                s.r2[block][lane] = sp.radius * sp.radius;
                s.real |= 1 << i;
            }
        }
        s
    }

    pub(crate) fn memory_bytes(&self) -> usize {
        4 * self.cx.len() * std::mem::size_of::<[f64; 4]>()
    }

    /// Un bit por primitiva de la lista: 1 si es una esfera que el rayo
    /// seguro no toca.
    #[inline]
    pub(crate) fn misses(&self, ray: &Ray) -> u64 {
        if self.real == 0 {
            return 0;
        }
        let (o, d) = (ray.origin, ray.direction);
        let mut mask = 0u64;
        for (block, (((cx, cy), cz), r2)) in self
            .cx
            .iter()
            .zip(&self.cy)
            .zip(&self.cz)
            .zip(&self.r2)
            .enumerate()
        {
            let mut out = [false; 4];
            for l in 0..4 {
                let (fx, fy, fz) = (o.x - cx[l], o.y - cy[l], o.z - cz[l]);
                let b = fx * d.x + fy * d.y + fz * d.z;
                let f2 = fx * fx + fy * fy + fz * fz;
                let c = f2 - r2[l];
                let b2 = b * b;
                out[l] = (c > 0.0 && b > 0.0) || b2 - c < -1e-12 * (b2 + f2 + r2[l]);
            }
            for (l, &m) in out.iter().enumerate() {
                mask |= u64::from(m) << (block * 4 + l);
            }
        }
        mask & self.real
    }
}
