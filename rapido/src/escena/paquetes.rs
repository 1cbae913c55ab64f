//! Paquetes: las muestras de un píxel, de cuatro en cuatro, trazadas
//! juntas. Con sobremuestreo, los rayos primarios de un píxel salen del
//! mismo ojo hacia casi el mismo punto; sus choques, sus sombras y sus
//! reflejos suelen coincidir. Aquí cada rayo es un carril de un
//! [`f64x4`]: los cuatro hacen las mismas operaciones, en el mismo orden
//! que [`CompiledScene::radiance`], y un carril que se aparta (otro
//! objeto, un rayo que no toca nada, una luz tapada) sólo queda fuera de
//! una máscara. IEEE da el mismo resultado por carril que la cuenta
//! escalar, así que los bits de cada muestra son los del camino escalar.
//!
//! Sólo para escenas sin transparencias (`transmit == 0` en todos los
//! objetos): la sombra es entonces 0 o 1, y cada rayo tiene a lo sumo un
//! hijo, el reflejo. Lo decide [`Packets::compile`].
//!
//! Además de trazar cuatro rayos por instrucción, el paquete se ahorra
//! pruebas que la cuenta exacta daría por perdidas, siempre con un margen
//! mucho mayor que sus errores de redondeo: los conos de dirección de cada
//! esfera vistos desde el ojo y desde cada luz ([`Cone`]), y una esfera
//! que envuelve a todas ([`Bound`]), con su cono desde cada luz. Una
//! esfera que el paquete se salta es una que, en cada carril, la prueba
//! exacta no habría tocado: los colores no cambian.

use super::{CompiledScene, NONE};
use practica1_vector::Vector3;
use practica2_color::{Color, Material};
use practica3_primitivas::Object;
use practica6_luces::{LightType, OFFSET_SCALE};
use wide::{CmpEq, CmpGe, CmpGt, CmpLe, CmpLt, CmpNe, f64x4};

/// Un número por carril (o una máscara: todos los bits de un carril
/// encendidos o apagados, como dan las comparaciones de [`f64x4`]).
type Lanes = f64x4;

/// Cuántos rayos lleva un paquete: los carriles de [`Lanes`].
const W: usize = 4;

/// Todos los bits de los carriles de un paquete, en [`bits`].
const ALL: u32 = (1 << W) - 1;

/// Cuatro vectores, uno por carril, en estructura de arreglos.
#[derive(Debug, Clone, Copy)]
struct Vec4 {
    x: Lanes,
    y: Lanes,
    z: Lanes,
}

impl Vec4 {
    /// El mismo vector en los cuatro carriles.
    #[inline(always)]
    fn splat(v: Vector3) -> Vec4 {
        Vec4 {
            x: Lanes::splat(v.x),
            y: Lanes::splat(v.y),
            z: Lanes::splat(v.z),
        }
    }

    /// El producto escalar por carril, en el orden de `Vector3::dot`.
    #[inline(always)]
    fn dot(self, v: Vec4) -> Lanes {
        self.x * v.x + self.y * v.y + self.z * v.z
    }

    #[inline(always)]
    fn add(self, v: Vec4) -> Vec4 {
        Vec4 {
            x: self.x + v.x,
            y: self.y + v.y,
            z: self.z + v.z,
        }
    }

    #[inline(always)]
    fn sub(self, v: Vec4) -> Vec4 {
        Vec4 {
            x: self.x - v.x,
            y: self.y - v.y,
            z: self.z - v.z,
        }
    }

    #[inline(always)]
    fn scale(self, k: Lanes) -> Vec4 {
        Vec4 {
            x: self.x * k,
            y: self.y * k,
            z: self.z * k,
        }
    }

    /// El vector con el signo cambiado en los carriles donde `sign` tiene
    /// el bit de signo (`sign` es `−0.0` o `0.0` por carril): `−v` bit por
    /// bit, como el `−` de `f64` (el `−` de `wide` resta de cero, y
    /// `0 − 0` no da `−0`).
    #[inline(always)]
    fn flip(self, sign: Lanes) -> Vec4 {
        Vec4 {
            x: self.x ^ sign,
            y: self.y ^ sign,
            z: self.z ^ sign,
        }
    }

    /// `v / |v|` por carril, como `Vector3::normalize`.
    #[inline(always)]
    fn normalize(self) -> Vec4 {
        let m = self.dot(self).sqrt();
        Vec4 {
            x: self.x / m,
            y: self.y / m,
            z: self.z / m,
        }
    }

    /// `this` donde `mask` está encendida, `other` donde no.
    #[inline(always)]
    fn pick(mask: Lanes, this: Vec4, other: Vec4) -> Vec4 {
        Vec4 {
            x: mask.blend(this.x, other.x),
            y: mask.blend(this.y, other.y),
            z: mask.blend(this.z, other.z),
        }
    }
}

/// Tres canales por carril: el color de cuatro muestras.
#[derive(Debug, Clone, Copy)]
struct Color4 {
    r: Lanes,
    g: Lanes,
    b: Lanes,
}

impl Color4 {
    const BLACK: Color4 = Color4 {
        r: Lanes::ZERO,
        g: Lanes::ZERO,
        b: Lanes::ZERO,
    };

    /// `self + add` donde `mask` está encendida; `self + 0` donde no. Un
    /// color que se acumula desde [`Color4::BLACK`] nunca es `−0` (`x + y`
    /// sólo da `−0` si los dos son `−0`), y para él sumar `+0` no cambia
    /// nada: es `self` donde `mask` está apagada, sin mezclar.
    #[inline(always)]
    fn add_where(self, mask: Lanes, add: Color4) -> Color4 {
        Color4 {
            r: self.r + (add.r & mask),
            g: self.g + (add.g & mask),
            b: self.b + (add.b & mask),
        }
    }

    /// `self + add` en todos los carriles.
    #[inline(always)]
    fn add(self, add: Color4) -> Color4 {
        Color4 {
            r: self.r + add.r,
            g: self.g + add.g,
            b: self.b + add.b,
        }
    }

    /// Cada canal por `k`, como `Color * f64`.
    #[inline(always)]
    fn scale(self, k: Lanes) -> Color4 {
        Color4 {
            r: self.r * k,
            g: self.g * k,
            b: self.b * k,
        }
    }

    /// El color `c` por carril, canal a canal (`Color * Color`).
    #[inline(always)]
    fn times(c: Color, m: Color4) -> Color4 {
        Color4 {
            r: Lanes::splat(c.r) * m.r,
            g: Lanes::splat(c.g) * m.g,
            b: Lanes::splat(c.b) * m.b,
        }
    }

    /// El color del carril `k`.
    #[inline(always)]
    fn lane(&self, k: usize) -> Color {
        Color::new(
            self.r.as_array_ref()[k],
            self.g.as_array_ref()[k],
            self.b.as_array_ref()[k],
        )
    }
}

/// Lo que el paquete necesita de un objeto, por su número en la escena:
/// si es esfera, su centro (o la normal del plano) y su material, copiado;
/// y lo mismo repetido en los carriles, para el paquete cuyos rayos tocan
/// todos este objeto ([`Look`]).
#[derive(Debug, Clone, Copy)]
struct Surface {
    sphere: bool,
    at: Vector3,
    material: Material,
    look: Look,
}

/// Lo que se ve en cada carril: esfera o no (máscara), centro o normal, y
/// los números del material que usa Phong.
#[derive(Debug, Clone, Copy)]
struct Look {
    sphere: Lanes,
    at: Vec4,
    color: Color4,
    diffuse: Lanes,
    specular: Lanes,
    reflect: Lanes,
}

/// Una máscara con todos los carriles encendidos (`true`) o apagados.
fn mask(on: bool) -> f64 {
    if on { f64::from_bits(u64::MAX) } else { 0.0 }
}

/// Una esfera del paquete, con cada número repetido en los cuatro
/// carriles: centro, `r²`, número de objeto (como lo escribe [`number`],
/// para compararlo por carril), `f = ojo − c` y `f·f` desde el ojo, y el
/// cono de direcciones desde el ojo en el que puede estar la esfera (ver
/// [`Cone`]).
#[derive(Debug, Clone, Copy)]
struct Ball {
    center: Vec4,
    r2: Lanes,
    object: Lanes,
    eye_f: Vec4,
    eye_ff: Lanes,
    eye_cone: Cone,
}

/// Un plano del paquete, repetido en los cuatro carriles: normal,
/// término `d`, número de objeto y `n·ojo + d`. `ties`: si un empate con
/// un objeto que se prueba antes (una esfera, o un plano anterior) lo
/// puede ganar, porque alguno de ellos va después en la escena.
#[derive(Debug, Clone, Copy)]
struct Flat {
    normal: Vec4,
    offset: Lanes,
    object: Lanes,
    from_eye: Lanes,
    ties: bool,
}

/// Una luz del paquete. La puntual lleva sus conos de sombra
/// ([`Shade`]).
#[derive(Debug, Clone)]
enum Lamp {
    Ambient(Color),
    Point(Vector3, Color, Box<Shade>),
}

/// El cono de direcciones, vistas desde una luz puntual (o desde el ojo),
/// en el que está una esfera: el rayo de sombra de un punto cuya dirección
/// hacia la luz, `to`, cumple `to·axis < cos_min` (y que no está lejísimos:
/// `limit < far`) pasa lejos de la esfera, y la prueba exacta daría
/// [`NONE`]. `axis = (luz − c)/D` con `D = |luz − c|`; `cos_min` es el
/// coseno del semiángulo del cono, `√(D² − r²)/D`, menos un margen
/// (`CONE_MARGIN`) mucho mayor que los errores de redondeo de las dos
/// cuentas. Una luz dentro de la esfera o casi en su superficie no tiene
/// cono: `cos_min = −2`, se prueba siempre. Desde el ojo, los rayos salen
/// del vértice: ver [`Cone::new`].
#[derive(Debug, Clone, Copy)]
struct Cone {
    axis: Vec4,
    cos_min: Lanes,
    far: Lanes,
}

/// Los conos de sombra de una luz puntual: el de cada esfera, y el de la
/// esfera que las envuelve a todas ([`Bound`]), si lo hay: un rayo de sombra
/// fuera de él no toca ninguna (cada esfera está dentro de la envolvente,
/// y su cono dentro del de la envolvente).
#[derive(Debug, Clone)]
struct Shade {
    cones: Vec<Cone>,
    group: Option<Cone>,
}

/// Una esfera que envuelve a todas las de la escena: centro y
/// `(R·(1 + 10⁻⁶))²`, repetidos en los carriles. Un rayo que pasa a más de
/// `R·(1 + 10⁻⁶)` de su centro (más un margen proporcional a la distancia
/// del origen al centro, ver [`Bound::misses`]) no toca ninguna esfera:
/// la prueba exacta de cada una se equivoca en mucho menos. `at` y
/// `radius2` son el centro y `R'² = (R·(1 + 10⁻⁶))²` sin repetir.
#[derive(Debug, Clone, Copy)]
struct Bound {
    center: Vec4,
    r2: Lanes,
    at: Vector3,
    radius2: f64,
}

impl Bound {
    /// La envolvente de las esferas `(centro, r²)`: el centro de su caja y
    /// el mayor `|c − centro| + r`. `None` con menos de dos esferas.
    fn new(spheres: &[(Vector3, f64)]) -> Option<Bound> {
        if spheres.len() < 2 {
            return None;
        }
        let far = Vector3::new(f64::INFINITY, f64::INFINITY, f64::INFINITY);
        let (mut lo, mut hi) = (far, -far);
        for &(c, r2) in spheres {
            let r = r2.sqrt();
            lo = Vector3::new(lo.x.min(c.x - r), lo.y.min(c.y - r), lo.z.min(c.z - r));
            hi = Vector3::new(hi.x.max(c.x + r), hi.y.max(c.y + r), hi.z.max(c.z + r));
        }
        let center = (lo + hi) * 0.5;
        let radius = spheres
            .iter()
            .map(|&(c, r2)| (c - center).module() + r2.sqrt())
            .fold(0.0, f64::max);
        let grown = radius * (1.0 + 1e-6);
        (grown.is_finite() && center.is_finite()).then(|| Bound {
            center: Vec4::splat(center),
            r2: Lanes::splat(grown * grown),
            at: center,
            radius2: grown * grown,
        })
    }

    /// Los carriles cuyo rayo `(o, d)` pasa lejos de la envolvente: con
    /// `g = centro − o` y `s = max(g·d, 0)`, el cuadrado de la distancia del
    /// centro al rayo, `g·g − s²`, pasa de `R'² + 10⁻¹²·g·g`. El término
    /// `10⁻¹²·g·g` da un margen de al menos `2.5·10⁻¹³·|g|` en la distancia,
    /// cientos de veces el error de la prueba exacta (unos `10⁻¹⁵·|f|`).
    #[inline(always)]
    fn misses(&self, o: Vec4, d: Vec4) -> Lanes {
        let g = self.center.sub(o);
        let gg = g.dot(g);
        let s = g.dot(d).fast_max(Lanes::ZERO);
        (gg - s * s).cmp_gt(self.r2 + gg * Lanes::splat(1e-12))
    }
}

/// El margen del coseno de un [`Cone`]: la prueba exacta tiene errores
/// relativos de unos 10⁻¹⁵; el cono los cubre de sobra.
const CONE_MARGIN: f64 = 1e-6;

impl Cone {
    /// El cono de la esfera `(center, r²)` desde la luz en `light`, para
    /// los rayos que van hacia la luz (`toward`) o, si no, para los que
    /// salen de ella (los del ojo: entonces `axis` es `(c − ojo)/D` y
    /// `far` infinito, porque su error sólo depende de `D`).
    fn new(light: Vector3, center: Vector3, r2: f64, toward: bool) -> Cone {
        let v = light - center;
        let d2 = v.dot(v);
        let open = d2 - r2;
        // Cerca del semiángulo recto el coseno cambia muy deprisa: sin cono.
        if open.is_nan() || open <= 1e-6 * d2 || !d2.is_finite() {
            return Cone {
                axis: Vec4::splat(Vector3::ZERO),
                cos_min: Lanes::splat(-2.0),
                far: Lanes::splat(f64::INFINITY),
            };
        }
        let d = d2.sqrt();
        let (axis, far) = if toward {
            (v / d, 1e5 * d)
        } else {
            (-(v / d), f64::INFINITY)
        };
        Cone {
            axis: Vec4::splat(axis),
            cos_min: Lanes::splat((open.sqrt() / d) - CONE_MARGIN),
            far: Lanes::splat(far),
        }
    }

    /// Los carriles cuyo rayo de sombra (dirección `to`, largo `limit`)
    /// pueden tocar la esfera.
    #[inline(always)]
    fn may_block(&self, to: Vec4, limit: Lanes) -> Lanes {
        to.dot(self.axis).cmp_ge(self.cos_min) | limit.cmp_ge(self.far)
    }

    /// Los carriles cuyo rayo desde el ojo (dirección `d`) pueden tocar la
    /// esfera.
    #[inline(always)]
    fn may_hit(&self, d: Vec4) -> Lanes {
        d.dot(self.axis).cmp_ge(self.cos_min)
    }
}

/// La escena preparada para los paquetes.
#[derive(Debug, Clone)]
pub(super) struct Packets {
    eye: Vector3,
    balls: Vec<Ball>,
    /// La envolvente de las esferas, para los rayos que no salen del ojo.
    bound: Option<Bound>,
    flats: Vec<Flat>,
    surfaces: Vec<Surface>,
    lamps: Vec<Lamp>,
    /// Las muestras de un píxel, de cuatro en cuatro.
    groups: Vec<Group>,
    /// `vhor`, `vver` y `vp` de la cámara, repetidos en los carriles.
    camera: [Vec4; 3],
}

/// Cuatro muestras de un píxel: su desplazamiento dentro del píxel,
/// `(i + 0.5)·paso` y `(j + 0.5)·paso` por carril (la muestra `(i, j)` en
/// el orden de la Práctica IX), los carriles que cuentan (un carril de más
/// repite la última muestra) y cuántos son.
#[derive(Debug, Clone, Copy)]
struct Group {
    dx: Lanes,
    dy: Lanes,
    live: Lanes,
    taken: usize,
}

/// El origen de los rayos de un paquete: el ojo (con `f` y `n·o + d` ya
/// calculados) o uno por carril.
#[derive(Debug, Clone, Copy)]
enum Origin {
    Eye,
    Lanes(Vec4),
}

/// `−0.0` en los carriles: con `^`, el `−x` de `f64` (cambia el bit de
/// signo; el `−` de `wide` resta de cero).
#[inline(always)]
fn minus() -> Lanes {
    Lanes::splat(-0.0)
}

/// Los carriles encendidos de una máscara, un bit por carril.
#[inline(always)]
fn bits(mask: Lanes) -> u32 {
    mask.move_mask() as u32
}

impl Packets {
    /// Los paquetes de la escena `scene`, si no tiene transparencias
    /// (todos los objetos con `transmit == 0`) y sobremuestrea (con una
    /// muestra por píxel no hay paquete). `materials`: los de la escena,
    /// ya comprobados.
    pub(super) fn compile(
        scene: &tema2_texturas::Scene,
        materials: &[Material],
    ) -> Option<Packets> {
        if scene.oversampling < 2 {
            return None;
        }
        let eye = scene.camera.position;
        let mut spheres = Vec::new();
        let mut out = Packets {
            eye,
            balls: Vec::new(),
            bound: None,
            flats: Vec::new(),
            surfaces: Vec::new(),
            lamps: Vec::new(),
            groups: Vec::new(),
            camera: [scene.camera.vhor, scene.camera.vver, scene.camera.vp].map(Vec4::splat),
        };
        for (i, o) in scene.objects.iter().enumerate() {
            let (sphere, at, material) = match o {
                Object::Sphere(s) => {
                    let f =
                        Vector3::new(eye.x - s.center.x, eye.y - s.center.y, eye.z - s.center.z);
                    let r2 = s.radius * s.radius;
                    spheres.push((s.center, r2));
                    out.balls.push(Ball {
                        center: Vec4::splat(s.center),
                        r2: Lanes::splat(r2),
                        object: Lanes::splat(number(i)),
                        eye_f: Vec4::splat(f),
                        eye_ff: Lanes::splat(f.x * f.x + f.y * f.y + f.z * f.z),
                        eye_cone: Cone::new(eye, s.center, r2, false),
                    });
                    (true, s.center, s.material)
                }
                Object::Plane(p) => {
                    out.flats.push(Flat {
                        normal: Vec4::splat(p.normal),
                        offset: Lanes::splat(p.distance),
                        object: Lanes::splat(number(i)),
                        from_eye: Lanes::splat(p.normal.dot(eye) + p.distance),
                        ties: false,
                    });
                    (false, p.normal, p.material)
                }
            };
            let material = *materials.get(material)?;
            if material.transmit != 0.0 {
                return None;
            }
            let look = Look {
                sphere: Lanes::splat(mask(sphere)),
                at: Vec4::splat(at),
                color: Color4 {
                    r: Lanes::splat(material.color.r),
                    g: Lanes::splat(material.color.g),
                    b: Lanes::splat(material.color.b),
                },
                diffuse: Lanes::splat(material.diffuse),
                specular: Lanes::splat(material.specular),
                reflect: Lanes::splat(material.reflect),
            };
            out.surfaces.push(Surface {
                sphere,
                at,
                material,
                look,
            });
        }
        out.bound = Bound::new(&spheres);
        out.lamps = scene
            .lights
            .iter()
            .map(|l| match l.kind {
                LightType::Ambient => Lamp::Ambient(l.color),
                LightType::Point => Lamp::Point(
                    l.position,
                    l.color,
                    Box::new(Shade {
                        cones: spheres
                            .iter()
                            .map(|&(c, r2)| Cone::new(l.position, c, r2, true))
                            .collect(),
                        // Sin cono (la luz dentro de la envolvente), no sirve.
                        group: out.bound.and_then(|b| {
                            let cone = Cone::new(l.position, b.at, b.radius2, true);
                            (cone.cos_min.as_array_ref()[0] > -2.0).then_some(cone)
                        }),
                    }),
                ),
            })
            .collect();
        // Un plano puede ganar un empate si alguna esfera va después de él
        // en la escena (los planos anteriores van antes: no ganan).
        let last_sphere = out
            .balls
            .iter()
            .map(|b| b.object.as_array_ref()[0])
            .fold(-1.0, f64::max);
        for flat in &mut out.flats {
            flat.ties = flat.object.as_array_ref()[0] < last_sphere;
        }
        let n = scene.oversampling;
        let (count, step) = (n * n, 1.0 / f64::from(n));
        out.groups = (0..count)
            .step_by(W)
            .map(|first| {
                let (mut dx, mut dy) = ([0.0; W], [0.0; W]);
                for k in 0..W {
                    let sample = (first + k as u32).min(count - 1);
                    let (i, j) = (sample / n, sample % n);
                    dx[k] = (f64::from(i) + 0.5) * step;
                    dy[k] = (f64::from(j) + 0.5) * step;
                }
                let taken = (count - first).min(W as u32) as usize;
                Group {
                    dx: Lanes::from(dx),
                    dy: Lanes::from(dy),
                    live: Lanes::from(std::array::from_fn(|k| mask(k < taken))),
                    taken,
                }
            })
            .collect();
        Some(out)
    }

    /// El choque más cercano de los cuatro rayos `(o, d)` (límite
    /// infinito), como [`CompiledScene::nearest`]: la distancia (o
    /// [`NONE`]) y el número de objeto por carril. Esferas en su orden y
    /// luego planos; un empate lo gana el objeto que va antes.
    #[inline(always)]
    fn nearest(&self, o: Origin, d: Vec4, live: Lanes) -> (Lanes, Lanes) {
        let limit = Lanes::splat(NONE);
        let zero = Lanes::ZERO;
        let mut best_t = limit;
        let mut best_object = zero;
        let balls = match (o, self.bound) {
            (Origin::Lanes(o), Some(bound)) if bits(live & !bound.misses(o, d)) == 0 => &[][..],
            _ => &self.balls[..],
        };
        for ball in balls {
            let (f, ff) = match o {
                Origin::Eye => {
                    if bits(ball.eye_cone.may_hit(d)) == 0 {
                        continue;
                    }
                    (ball.eye_f, ball.eye_ff)
                }
                Origin::Lanes(o) => {
                    let f = o.sub(ball.center);
                    (f, f.dot(f))
                }
            };
            let Some(t) = sphere_distance(f, ff, ball.r2, d, limit) else {
                continue;
            };
            let closer = t.cmp_lt(best_t);
            best_t = closer.blend(t, best_t);
            best_object = closer.blend(ball.object, best_object);
        }
        for flat in &self.flats {
            let n = flat.normal;
            let at = match o {
                Origin::Eye => flat.from_eye,
                Origin::Lanes(o) => n.dot(o) + flat.offset,
            };
            // `t < best_t` ya dice `t < limit`, y un empate en `∞` no
            // puede ganar (sin choque, `best_object` es 0).
            let t = plane_crossing(n, at, d);
            let object = flat.object;
            let mut wins = t.cmp_lt(best_t);
            if flat.ties {
                wins |= t.cmp_eq(best_t) & object.cmp_lt(best_object);
            }
            wins &= t.cmp_gt(zero);
            best_t = wins.blend(t, best_t);
            best_object = wins.blend(object, best_object);
        }
        (best_t, best_object)
    }

    /// Los carriles (de los de `need`; los demás no importan) cuya luz
    /// tapa algún objeto: el segmento de `origin` a la luz, con `to` su
    /// dirección unitaria y `limit` su largo; `shade`, los conos de esa
    /// luz. Todos los objetos son opacos: basta uno, en cualquier orden.
    #[inline(always)]
    fn blocked(&self, origin: Vec4, to: Vec4, limit: Lanes, need: Lanes, shade: &Shade) -> Lanes {
        let mut blocked = Lanes::ZERO;
        let want = bits(need);
        let balls = match shade.group {
            Some(cone) if want & bits(cone.may_block(to, limit)) == 0 => &[][..],
            _ => &self.balls[..],
        };
        for (ball, cone) in balls.iter().zip(&shade.cones) {
            if want & !bits(blocked) & bits(cone.may_block(to, limit)) == 0 {
                continue;
            }
            let f = origin.sub(ball.center);
            blocked |= sphere_blocks(f, f.dot(f), ball.r2, to, limit);
            if want & !bits(blocked) == 0 {
                return blocked;
            }
        }
        for flat in &self.flats {
            let n = flat.normal;
            let at = n.dot(origin) + flat.offset;
            blocked |= plane_distance(n, at, to, limit).cmp_ne(Lanes::splat(NONE));
        }
        blocked
    }

    /// El color de los cuatro rayos `(o, d)` de la profundidad `depth` en
    /// los carriles de `live` (en los demás, lo que salga): Phong y el
    /// reflejo, como [`CompiledScene::radiance`] sin la refracción.
    fn radiance(&self, o: Origin, d: Vec4, live: Lanes, depth: u32, max_depth: u32) -> Color4 {
        let (t, object) = self.nearest(o, d, live);
        let hit = live & t.cmp_ne(Lanes::splat(NONE));
        let hits = bits(hit);
        if hits == 0 {
            return Color4::BLACK;
        }
        let o = match o {
            Origin::Eye => Vec4::splat(self.eye),
            Origin::Lanes(o) => o,
        };
        // El punto: `o + d·t`.
        let point = o.add(d.scale(t));
        // Lo de cada carril: el objeto que tocó y su material.
        let objects = object.to_array();
        let first = objects[hits.trailing_zeros() as usize];
        // Casi siempre los cuatro rayos tocan el mismo objeto: entonces
        // sus números ya están repetidos en los carriles.
        let uniform = bits(object.cmp_eq(Lanes::splat(first))) & hits == hits;
        let one = &self.surfaces[first.to_bits() as usize];
        let s: [&Surface; W] = if uniform {
            [one; W]
        } else {
            std::array::from_fn(|k| {
                // Un carril sin choque mira el objeto del primero que chocó.
                let at = if hits >> k & 1 != 0 {
                    objects[k]
                } else {
                    first
                };
                &self.surfaces[at.to_bits() as usize]
            })
        };
        let gathered;
        let (look, normal) = if uniform {
            let normal = if one.sphere {
                point.sub(one.look.at).normalize()
            } else {
                one.look.at
            };
            (&one.look, normal)
        } else {
            let gather = |f: &dyn Fn(&Surface) -> f64| Lanes::from(s.map(f));
            let at = Vec4 {
                x: gather(&|s| s.at.x),
                y: gather(&|s| s.at.y),
                z: gather(&|s| s.at.z),
            };
            let look = Look {
                sphere: gather(&|s| mask(s.sphere)),
                at,
                color: Color4 {
                    r: gather(&|s| s.material.color.r),
                    g: gather(&|s| s.material.color.g),
                    b: gather(&|s| s.material.color.b),
                },
                diffuse: gather(&|s| s.material.diffuse),
                specular: gather(&|s| s.material.specular),
                reflect: gather(&|s| s.material.reflect),
            };
            let normal = Vec4::pick(look.sphere, point.sub(at).normalize(), at);
            gathered = look;
            (&gathered, normal)
        };
        let &Look {
            color: color_of,
            diffuse,
            specular,
            reflect,
            ..
        } = look;
        let zero = Lanes::ZERO;
        let sign = minus();
        // `facing`: la normal hacia el rayo (`−n` si `n·d > 0`).
        let nd = normal.dot(d);
        let facing = normal.flip(nd.cmp_gt(zero) & sign);
        // `fast_max` no es el `max` de `f64` si hay un NaN; pero con un NaN
        // en el punto el color no depende de `lift` (la luz y el reflejo
        // salen NaN y no suman nada), así que da lo mismo.
        let max_abs = point
            .x
            .abs()
            .fast_max(point.y.abs())
            .fast_max(point.z.abs());
        let lift = Lanes::splat(OFFSET_SCALE) * (max_abs + t);
        // El punto despegado hacia el lado de `n` en que `n·toward ≥ 0`
        // marca: `p + n·lift`, o `p − n·lift`, que es `p + (−n)·lift` bit
        // por bit.
        let away = |ahead: Lanes| point.add(normal.flip(sign & !ahead).scale(lift));
        // `view = −d` y `n·(−d) = −(n·d)` exactamente: `n·view ≥ 0` es
        // `n·d ≤ 0`.
        let origin = away(nd.cmp_le(zero));
        let mut color = Color4::BLACK;
        for lamp in &self.lamps {
            match *lamp {
                // Los carriles sin choque se borran al final.
                Lamp::Ambient(c) => color = color.add(Color4::times(c, color_of)),
                Lamp::Point(position, c, ref shade) => {
                    let l = Vec4::splat(position).sub(point).normalize();
                    let cos = facing.dot(l);
                    let need = hit & cos.cmp_gt(zero);
                    if bits(need) == 0 {
                        continue;
                    }
                    let to_light = Vec4::splat(position).sub(origin);
                    let limit = to_light.dot(to_light).sqrt();
                    let to = Vec4 {
                        x: to_light.x / limit,
                        y: to_light.y / limit,
                        z: to_light.z / limit,
                    };
                    let lit = need & !self.blocked(origin, to, limit, need, shade);
                    if bits(lit) == 0 {
                        continue;
                    }
                    let diffusing = lit & diffuse.cmp_gt(zero);
                    if bits(diffusing) != 0 {
                        color = color
                            .add_where(diffusing, Color4::times(c, color_of).scale(diffuse * cos));
                    }
                    // `a·view = a·(−d) = −(a·d)` bit por bit.
                    let glossy = lit & specular.cmp_gt(zero);
                    if bits(glossy) == 0 {
                        continue;
                    }
                    let rv = facing.scale(Lanes::splat(2.0) * cos).sub(l).dot(d) ^ sign;
                    let shining = glossy & rv.cmp_gt(zero);
                    let shine = bits(shining);
                    if shine != 0 {
                        let rv = rv.to_array();
                        let mut power = [0.0; W];
                        for k in 0..W {
                            if shine >> k & 1 != 0 {
                                power[k] = rv[k].powf(s[k].material.shininess);
                            }
                        }
                        let k = specular * Lanes::from(power);
                        let add = Color4 {
                            r: Lanes::splat(c.r) * k,
                            g: Lanes::splat(c.g) * k,
                            b: Lanes::splat(c.b) * k,
                        };
                        color = color.add_where(shining, add);
                    }
                }
            }
        }
        let local = Color4 {
            r: color.r & hit,
            g: color.g & hit,
            b: color.b & hit,
        };
        if depth >= max_depth {
            return local;
        }
        let bounce = hit & reflect.cmp_gt(zero);
        if bits(bounce) == 0 {
            return local;
        }
        let direction = d.sub(facing.scale(Lanes::splat(2.0) * d.dot(facing)));
        let next = self.radiance(
            Origin::Lanes(away(normal.dot(direction).cmp_ge(zero))),
            direction.normalize(),
            bounce,
            depth + 1,
            max_depth,
        );
        local.add_where(bounce, next.scale(reflect))
    }
}

/// Las raíces de los cuatro rayos `(o, d)` en una esfera, por carril: las
/// dos etapas de la prueba escalar (el descarte de `Block::survivors` y la
/// raíz de `exact_root`) con las mismas cuentas. `f = o − c`, `ff = f·f`.
/// Devuelve las dos raíces `(lo, hi)` y los carriles descartados; `None`
/// si el descarte deja fuera los cuatro (todos darían [`NONE`]).
///
/// Las raíces salen ordenadas como en `exact_root` con `minpd`/`maxpd`
/// en vez de la comparación `p <= q`: dan lo mismo salvo en el signo de
/// un cero (y un cero nunca está en `(0, limit)`) y con un NaN (los dos
/// eligen `q` para `lo` y `p` para `hi`). Un discriminante negativo da
/// NaN en las dos raíces, y `q = 0` da `±0` y `p = c/0` (infinito o NaN):
/// ninguna cae en `(0, limit)`, como el [`NONE`] de la prueba escalar.
#[inline(always)]
fn sphere_roots(f: Vec4, ff: Lanes, r2: Lanes, d: Vec4) -> Option<(Lanes, Lanes, Lanes)> {
    let zero = Lanes::ZERO;
    let fd = f.dot(d);
    let c = ff - r2;
    let fd2 = fd * fd;
    let outward = c.cmp_gt(zero) & fd.cmp_gt(zero);
    let far_off = (fd2 - c).cmp_lt(Lanes::splat(-1e-12) * (fd2 + ff + r2));
    let cut = outward | far_off;
    if bits(cut) == ALL {
        return None;
    }
    let across = f.sub(d.scale(fd));
    let disc = r2 - across.dot(across);
    // `√disc` no tiene signo (o es NaN): `copysign` es cambiarle el signo
    // donde `fd` lo tiene.
    let q = (fd + (disc.sqrt() ^ (fd & minus()))) ^ minus();
    let p = c / q;
    Some((p.fast_min(q), q.fast_max(p), cut))
}

/// La distancia de los cuatro rayos a una esfera en `(0, limit)`, o
/// [`NONE`], por carril, como la prueba escalar (ver [`sphere_roots`]).
/// `None` si el descarte deja fuera los cuatro carriles.
#[inline(always)]
fn sphere_distance(f: Vec4, ff: Lanes, r2: Lanes, d: Vec4, limit: Lanes) -> Option<Lanes> {
    let (lo, hi, cut) = sphere_roots(f, ff, r2, d)?;
    let zero = Lanes::ZERO;
    let none = Lanes::splat(NONE);
    let inside = |t: Lanes| t.cmp_gt(zero) & t.cmp_lt(limit);
    let t = inside(lo).blend(lo, inside(hi).blend(hi, none));
    Some(cut.blend(none, t))
}

/// Los carriles cuyo rayo toca la esfera en `(0, limit)`: los que no
/// darían [`NONE`] en [`sphere_distance`].
#[inline(always)]
fn sphere_blocks(f: Vec4, ff: Lanes, r2: Lanes, d: Vec4, limit: Lanes) -> Lanes {
    let Some((lo, hi, cut)) = sphere_roots(f, ff, r2, d) else {
        return Lanes::ZERO;
    };
    let zero = Lanes::ZERO;
    let inside = |t: Lanes| t.cmp_gt(zero) & t.cmp_lt(limit);
    (inside(lo) | inside(hi)) & !cut
}

/// La distancia de los cuatro rayos a un plano `n·p + d = 0` en
/// `(0, limit)`, o [`NONE`], como la escalar; `at` es `n·o + d`.
#[inline(always)]
fn plane_distance(n: Vec4, at: Lanes, d: Vec4, limit: Lanes) -> Lanes {
    let t = plane_crossing(n, at, d);
    (t.cmp_gt(Lanes::ZERO) & t.cmp_lt(limit)).blend(t, Lanes::splat(NONE))
}

/// `−(n·o + d)/(n·dir)` por carril, sin mirar si cae en `(0, limit)`. La
/// prueba escalar descarta `n·dir = 0`; aquí no hace falta: da `±∞` o
/// NaN, y ninguno de los dos está en `(0, limit)`.
#[inline(always)]
fn plane_crossing(n: Vec4, at: Lanes, d: Vec4) -> Lanes {
    (at ^ minus()) / n.dot(d)
}

impl CompiledScene {
    /// El promedio de las N×N muestras del píxel `(x, y)`, trazadas de
    /// cuatro en cuatro: las mismas muestras, en el mismo orden y con las
    /// mismas cuentas que el `render_pixel` escalar.
    pub(super) fn render_pixel_in_packets(&self, packets: &Packets, x: usize, y: usize) -> Color {
        let cam = &packets.camera;
        let (x, y) = (Lanes::splat(x as f64), Lanes::splat(y as f64));
        let mut sum = Color::BLACK;
        for group in &packets.groups {
            let (sx, sy) = (x + group.dx, y + group.dy);
            let d = cam[0]
                .scale(sx)
                .add(cam[1].scale(sy))
                .add(cam[2])
                .normalize();
            let colors = packets.radiance(Origin::Eye, d, group.live, 0, self.depth);
            for k in 0..group.taken {
                sum += colors.lane(k);
            }
        }
        let n = f64::from(self.oversampling);
        sum / (n * n)
    }
}

/// El número de objeto `i` como `f64` para los carriles: el `f64` cuyos
/// bits son `i` (un subnormal; `0` es `+0.0`). Se compara como número
/// (`a < b` si `i < j`), se mezcla como bits, y `to_bits` lo devuelve sin
/// convertir.
fn number(i: usize) -> f64 {
    f64::from_bits(i as u64)
}
