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

use super::{CompiledScene, NONE};
use practica1_vector::Vector3;
use practica2_color::{Color, Material};
use practica3_primitivas::Object;
use practica6_luces::{LightType, OFFSET_SCALE};
use wide::{CmpEq, CmpGe, CmpGt, CmpLe, CmpLt, CmpNe, f64x4};

/// Un número por carril (o una máscara: todos los bits de un carril
/// encendidos o apagados, como dan las comparaciones de [`f64x4`]).
type Lanes = f64x4;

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

    #[inline(always)]
    fn neg(self) -> Vec4 {
        Vec4 {
            x: -self.x,
            y: -self.y,
            z: -self.z,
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

    /// `self` donde `mask` está encendida, `other` donde no.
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

    /// `self + add` donde `mask` está encendida; `self` donde no (sin sumar
    /// un cero: `−0 + 0` no da `−0`).
    #[inline(always)]
    fn add_where(self, mask: Lanes, add: Color4) -> Color4 {
        Color4 {
            r: mask.blend(self.r + add.r, self.r),
            g: mask.blend(self.g + add.g, self.g),
            b: mask.blend(self.b + add.b, self.b),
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
/// si es esfera, su centro (o la normal del plano) y su material, copiado.
#[derive(Debug, Clone, Copy)]
struct Surface {
    sphere: bool,
    at: Vector3,
    material: Material,
}

/// Una esfera del paquete: centro, `r²`, número de objeto (en `f64`, para
/// compararlo por carril) y `f = ojo − c`, `f·f` desde el ojo.
#[derive(Debug, Clone, Copy)]
struct Ball {
    center: Vector3,
    r2: f64,
    object: f64,
    eye_f: Vector3,
    eye_ff: f64,
}

/// Un plano del paquete: normal, término `d`, número de objeto y
/// `n·ojo + d`.
#[derive(Debug, Clone, Copy)]
struct Flat {
    normal: Vector3,
    offset: f64,
    object: f64,
    from_eye: f64,
}

/// Una luz del paquete.
#[derive(Debug, Clone, Copy)]
enum Lamp {
    Ambient(Color),
    Point(Vector3, Color),
}

/// La escena preparada para los paquetes.
#[derive(Debug, Clone)]
pub(super) struct Packets {
    eye: Vector3,
    balls: Vec<Ball>,
    flats: Vec<Flat>,
    surfaces: Vec<Surface>,
    lamps: Vec<Lamp>,
}

/// El origen de los rayos de un paquete: el ojo (con `f` y `n·o + d` ya
/// calculados) o uno por carril.
#[derive(Debug, Clone, Copy)]
enum Origin {
    Eye,
    Lanes(Vec4),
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
        let mut out = Packets {
            eye,
            balls: Vec::new(),
            flats: Vec::new(),
            surfaces: Vec::new(),
            lamps: Vec::new(),
        };
        for (i, o) in scene.objects.iter().enumerate() {
            let (sphere, at, material) = match o {
                Object::Sphere(s) => {
                    let f =
                        Vector3::new(eye.x - s.center.x, eye.y - s.center.y, eye.z - s.center.z);
                    out.balls.push(Ball {
                        center: s.center,
                        r2: s.radius * s.radius,
                        object: i as f64,
                        eye_f: f,
                        eye_ff: f.x * f.x + f.y * f.y + f.z * f.z,
                    });
                    (true, s.center, s.material)
                }
                Object::Plane(p) => {
                    out.flats.push(Flat {
                        normal: p.normal,
                        offset: p.distance,
                        object: i as f64,
                        from_eye: p.normal.dot(eye) + p.distance,
                    });
                    (false, p.normal, p.material)
                }
            };
            let material = *materials.get(material)?;
            if material.transmit != 0.0 {
                return None;
            }
            out.surfaces.push(Surface {
                sphere,
                at,
                material,
            });
        }
        out.lamps = scene
            .lights
            .iter()
            .map(|l| match l.kind {
                LightType::Ambient => Lamp::Ambient(l.color),
                LightType::Point => Lamp::Point(l.position, l.color),
            })
            .collect();
        Some(out)
    }

    /// El choque más cercano de los cuatro rayos `(o, d)` (límite
    /// infinito), como [`CompiledScene::nearest`]: la distancia (o
    /// [`NONE`]) y el número de objeto por carril. Esferas en su orden y
    /// luego planos; un empate lo gana el objeto que va antes.
    #[inline(always)]
    fn nearest(&self, o: Origin, d: Vec4) -> (Lanes, Lanes) {
        let limit = Lanes::splat(NONE);
        let zero = Lanes::ZERO;
        let mut best_t = limit;
        let mut best_object = zero;
        for ball in &self.balls {
            let (f, ff) = match o {
                Origin::Eye => (Vec4::splat(ball.eye_f), Lanes::splat(ball.eye_ff)),
                Origin::Lanes(o) => {
                    let f = o.sub(Vec4::splat(ball.center));
                    (f, f.dot(f))
                }
            };
            let t = sphere_distance(f, ff, ball.r2, d, limit);
            let closer = t.cmp_lt(best_t);
            best_t = closer.blend(t, best_t);
            best_object = closer.blend(Lanes::splat(ball.object), best_object);
        }
        for flat in &self.flats {
            let n = Vec4::splat(flat.normal);
            let at = match o {
                Origin::Eye => Lanes::splat(flat.from_eye),
                Origin::Lanes(o) => n.dot(o) + Lanes::splat(flat.offset),
            };
            let t = plane_distance(n, at, d, limit);
            let object = Lanes::splat(flat.object);
            let wins = t.cmp_lt(best_t) | (t.cmp_eq(best_t) & object.cmp_lt(best_object));
            best_t = wins.blend(t, best_t);
            best_object = wins.blend(object, best_object);
        }
        (best_t, best_object)
    }

    /// Los carriles de `need` cuya luz, en `light`, tapa algún objeto: el
    /// segmento de `origin` a la luz, con `to` su dirección unitaria y
    /// `limit` su largo. Todos los objetos son opacos: basta uno.
    #[inline(always)]
    fn blocked(&self, origin: Vec4, to: Vec4, limit: Lanes, need: Lanes) -> Lanes {
        let mut blocked = Lanes::ZERO;
        let want = bits(need);
        for ball in &self.balls {
            let f = origin.sub(Vec4::splat(ball.center));
            let t = sphere_distance(f, f.dot(f), ball.r2, to, limit);
            blocked |= t.cmp_ne(Lanes::splat(NONE));
            if want & !bits(blocked) == 0 {
                return blocked;
            }
        }
        for flat in &self.flats {
            let n = Vec4::splat(flat.normal);
            let at = n.dot(origin) + Lanes::splat(flat.offset);
            blocked |= plane_distance(n, at, to, limit).cmp_ne(Lanes::splat(NONE));
        }
        blocked
    }

    /// El color de los cuatro rayos `(o, d)` de la profundidad `depth` en
    /// los carriles de `live` (en los demás, lo que salga): Phong y el
    /// reflejo, como [`CompiledScene::radiance`] sin la refracción.
    fn radiance(&self, o: Origin, d: Vec4, live: Lanes, depth: u32, max_depth: u32) -> Color4 {
        let (t, object) = self.nearest(o, d);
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
        let surface = |k: usize| &self.surfaces[objects[k] as usize];
        let s = [surface(0), surface(1), surface(2), surface(3)];
        let gather =
            |f: &dyn Fn(&Surface) -> f64| Lanes::from([f(s[0]), f(s[1]), f(s[2]), f(s[3])]);
        let at = Vec4 {
            x: gather(&|s| s.at.x),
            y: gather(&|s| s.at.y),
            z: gather(&|s| s.at.z),
        };
        let sphere = Lanes::from([s[0], s[1], s[2], s[3]].map(|s| {
            if s.sphere {
                f64::from_bits(u64::MAX)
            } else {
                0.0
            }
        }));
        let normal = Vec4::pick(sphere, point.sub(at).normalize(), at);
        let color_of = Color4 {
            r: gather(&|s| s.material.color.r),
            g: gather(&|s| s.material.color.g),
            b: gather(&|s| s.material.color.b),
        };
        let diffuse = gather(&|s| s.material.diffuse);
        let specular = gather(&|s| s.material.specular);
        let reflect = gather(&|s| s.material.reflect);
        let zero = Lanes::ZERO;
        let facing = Vec4::pick(normal.dot(d).cmp_gt(zero), normal.neg(), normal);
        let view = d.neg();
        let max_abs = point.x.abs().max(point.y.abs()).max(point.z.abs());
        let lift = Lanes::splat(OFFSET_SCALE) * (max_abs + t);
        let away = |toward: Vec4| {
            Vec4::pick(
                normal.dot(toward).cmp_ge(zero),
                point.add(normal.scale(lift)),
                point.sub(normal.scale(lift)),
            )
        };
        let origin = away(view);
        let mut color = Color4::BLACK;
        for lamp in &self.lamps {
            match *lamp {
                Lamp::Ambient(c) => color = color.add_where(hit, Color4::times(c, color_of)),
                Lamp::Point(position, c) => {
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
                    let lit = need & !self.blocked(origin, to, limit, need);
                    if bits(lit) == 0 {
                        continue;
                    }
                    let diffusing = lit & diffuse.cmp_gt(zero);
                    if bits(diffusing) != 0 {
                        color = color
                            .add_where(diffusing, Color4::times(c, color_of).scale(diffuse * cos));
                    }
                    let rv = facing.scale(Lanes::splat(2.0) * cos).sub(l).dot(view);
                    let shining = lit & specular.cmp_gt(zero) & rv.cmp_gt(zero);
                    let shine = bits(shining);
                    if shine != 0 {
                        let rv = rv.to_array();
                        let mut power = [0.0; 4];
                        for k in 0..4 {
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
            r: hit.blend(color.r, zero),
            g: hit.blend(color.g, zero),
            b: hit.blend(color.b, zero),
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
            Origin::Lanes(away(direction)),
            direction.normalize(),
            bounce,
            depth + 1,
            max_depth,
        );
        local.add_where(bounce, next.scale(reflect))
    }
}

/// La distancia de los cuatro rayos `(o, d)` a una esfera en `(0, limit)`,
/// o [`NONE`], por carril: las dos etapas de la prueba escalar (el
/// descarte de `Block::survivors` y la raíz de `exact_root`) con las
/// mismas cuentas. `f = o − c`, `ff = f·f`.
#[inline(always)]
fn sphere_distance(f: Vec4, ff: Lanes, r2: f64, d: Vec4, limit: Lanes) -> Lanes {
    let zero = Lanes::ZERO;
    let none = Lanes::splat(NONE);
    let r2 = Lanes::splat(r2);
    let fd = f.dot(d);
    let c = ff - r2;
    let fd2 = fd * fd;
    let outward = c.cmp_gt(zero) & fd.cmp_gt(zero);
    let far_off = (fd2 - c).cmp_lt(Lanes::splat(-1e-12) * (fd2 + ff + r2));
    let cut = outward | far_off;
    if bits(cut) == 0b1111 {
        return none;
    }
    let across = f.sub(d.scale(fd));
    let disc = r2 - across.dot(across);
    let q = -(fd + disc.sqrt().copysign(fd));
    let p = c / q;
    let ordered = p.cmp_le(q);
    let lo = ordered.blend(p, q);
    let hi = ordered.blend(q, p);
    let inside = |t: Lanes| t.cmp_gt(zero) & t.cmp_lt(limit);
    let t = inside(lo).blend(lo, inside(hi).blend(hi, none));
    // Fuera: los descartados, el discriminante negativo (o NaN) y `q = 0`.
    let valid = disc.cmp_ge(zero) & !cut & q.cmp_ne(zero);
    valid.blend(t, none)
}

/// La distancia de los cuatro rayos a un plano `n·p + d = 0` en
/// `(0, limit)`, o [`NONE`], como la escalar; `at` es `n·o + d`.
#[inline(always)]
fn plane_distance(n: Vec4, at: Lanes, d: Vec4, limit: Lanes) -> Lanes {
    let zero = Lanes::ZERO;
    let toward = n.dot(d);
    let t = -at / toward;
    let valid = toward.cmp_ne(zero) & t.cmp_gt(zero) & t.cmp_lt(limit);
    valid.blend(t, Lanes::splat(NONE))
}

impl CompiledScene {
    /// El promedio de las N×N muestras del píxel `(x, y)`, trazadas de
    /// cuatro en cuatro: las mismas muestras, en el mismo orden y con las
    /// mismas cuentas que el `render_pixel` escalar.
    pub(super) fn render_pixel_in_packets(&self, packets: &Packets, x: usize, y: usize) -> Color {
        let n = self.oversampling;
        let count = n * n;
        let step = 1.0 / f64::from(n);
        let cam = &self.camera;
        let mut sum = Color::BLACK;
        for first in (0..count).step_by(4) {
            let (mut sx, mut sy) = ([0.0; 4], [0.0; 4]);
            for k in 0..4 {
                // Un carril de más repite la última muestra (y no cuenta).
                let sample = (first + k as u32).min(count - 1);
                let (i, j) = (sample / n, sample % n);
                sx[k] = x as f64 + (f64::from(i) + 0.5) * step;
                sy[k] = y as f64 + (f64::from(j) + 0.5) * step;
            }
            let (sx, sy) = (Lanes::from(sx), Lanes::from(sy));
            let d = Vec4::splat(cam.vhor)
                .scale(sx)
                .add(Vec4::splat(cam.vver).scale(sy))
                .add(Vec4::splat(cam.vp))
                .normalize();
            let taken = (count - first).min(4) as usize;
            let live = Lanes::from([0, 1, 2, 3].map(|k| {
                if k < taken {
                    f64::from_bits(u64::MAX)
                } else {
                    0.0
                }
            }));
            let colors = packets.radiance(Origin::Eye, d, live, 0, self.depth);
            for k in 0..taken {
                sum += colors.lane(k);
            }
        }
        let n = f64::from(n);
        sum / (n * n)
    }
}
