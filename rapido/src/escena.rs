//! La escena de la tesis compilada para la máquina: esferas en
//! estructura de arreglos, planos aparte, luces y materiales copiados, sin
//! rasgos ni `Hit` en el camino de cada rayo. Da, bit por bit, los colores
//! de `Oversampled<Whitted<FinalWorld>>` del programa final (ver el README
//! del *crate* y el capítulo «Velocidad» del libro).

use practica1_vector::Vector3;
use practica2_color::{Color, Material};
use practica3_primitivas::Object;
use practica4_escena::Camera;
use practica5_trazado::{Ray, Raytracer};
use practica6_luces::{LightType, OFFSET_SCALE};
use practica8_reflexion::{reflect, refract};
use tema4_estructuras::BVH_THRESHOLD;
use wide::{CmpGt, CmpLt, f64x4};

mod paquetes;

/// Cuántas esferas se prueban juntas: un bloque de arreglos de cuatro.
const LANES: usize = 4;

/// Sin choque: la distancia de una esfera o un plano que el rayo no toca.
const NONE: f64 = f64::INFINITY;

/// Cuatro esferas en estructura de arreglos: las coordenadas del centro y
/// el radio al cuadrado (`radius * radius`, la misma cuenta que hace la
/// prueba de la Práctica V en cada rayo), un carril por esfera. `live`
/// tiene un bit por carril ocupado: el último bloque puede quedar a medias.
#[derive(Debug, Clone, Copy)]
struct Block {
    cx: f64x4,
    cy: f64x4,
    cz: f64x4,
    r2: f64x4,
    live: u32,
}

/// Lo que sólo depende del origen del rayo y de la esfera: `f = o − c` y
/// `f·f`, por carril. Los rayos primarios salen todos del ojo: se calcula
/// una vez.
#[derive(Debug, Clone, Copy)]
struct Offsets {
    fx: f64x4,
    fy: f64x4,
    fz: f64x4,
    ff: f64x4,
}

impl Block {
    /// `f` y `f·f` de los cuatro carriles para un rayo que sale de `o`.
    #[inline(always)]
    fn offsets(&self, o: Vector3) -> Offsets {
        let fx = f64x4::splat(o.x) - self.cx;
        let fy = f64x4::splat(o.y) - self.cy;
        let fz = f64x4::splat(o.z) - self.cz;
        Offsets {
            fx,
            fy,
            fz,
            ff: fx * fx + fy * fy + fz * fz,
        }
    }

    /// La primera etapa de la prueba de `Object::intersect` de la Práctica
    /// V para los cuatro carriles a la vez: `f·d`, `|f|² − r²` y el
    /// descarte barato (el rayo se aleja desde fuera, o el discriminante con
    /// cancelación es negativo por mucho más que su error). Los bits de
    /// `alive` son los carriles que lo pasan: sólo para ellos hace falta la
    /// segunda etapa ([`Survivors::distance`]).
    #[inline(always)]
    fn survivors(&self, s: &Offsets, d: Vector3) -> Survivors {
        let zero = f64x4::splat(0.0);
        let fd = s.fx * f64x4::splat(d.x) + s.fy * f64x4::splat(d.y) + s.fz * f64x4::splat(d.z);
        let c = s.ff - self.r2;
        let fd2 = fd * fd;
        let outward = c.cmp_gt(zero) & fd.cmp_gt(zero);
        let far_off = (fd2 - c).cmp_lt(f64x4::splat(-1e-12) * (fd2 + s.ff + self.r2));
        let cut = (outward | far_off).move_mask() as u32;
        Survivors {
            fd,
            c,
            alive: !cut & self.live,
        }
    }
}

/// Lo que deja la primera etapa de un bloque: `f·d` y `c = |f|² − r²` por
/// carril, y los carriles que siguen.
#[derive(Debug, Clone, Copy)]
struct Survivors {
    fd: f64x4,
    c: f64x4,
    alive: u32,
}

impl Survivors {
    /// La distancia a la esfera del carril `k` en `(0, limit)`, o [`NONE`]
    /// (la segunda etapa: ver [`exact_root`]).
    #[inline(always)]
    fn distance(&self, block: &Block, s: &Offsets, k: usize, d: Vector3, limit: f64) -> f64 {
        let lane = |v: f64x4| v.as_array_ref()[k];
        exact_root(
            Vector3::new(lane(s.fx), lane(s.fy), lane(s.fz)),
            d,
            lane(self.fd),
            lane(self.c),
            lane(block.r2),
            limit,
        )
    }
}

/// Los índices de los bits encendidos de `mask`, del menor al mayor.
#[inline(always)]
fn lanes(mut mask: u32) -> impl Iterator<Item = usize> {
    std::iter::from_fn(move || {
        (mask != 0).then(|| {
            let k = mask.trailing_zeros() as usize;
            mask &= mask - 1;
            k
        })
    })
}

/// La segunda etapa de la prueba de una esfera que pasó el descarte: el
/// discriminante estable `r² − |f − (f·d)d|²`, la raíz cercana sin
/// cancelación y la otra por `t₀·t₁ = c`; la primera de las dos en
/// `(0, limit)`, o [`NONE`].
#[inline(always)]
fn exact_root(f: Vector3, d: Vector3, fd: f64, c: f64, r2: f64, limit: f64) -> f64 {
    let across = f - d * fd;
    let disc = r2 - across.dot(across);
    if disc.is_nan() || disc < 0.0 {
        return NONE;
    }
    let q = -(fd + disc.sqrt().copysign(fd));
    let (lo, hi) = match (q == 0.0, c / q) {
        (true, _) => (0.0, 0.0),
        (false, p) if p <= q => (p, q),
        (false, p) => (q, p),
    };
    let inside = |t: f64| t > 0.0 && t < limit;
    match (inside(lo), inside(hi)) {
        (true, _) => lo,
        (false, true) => hi,
        _ => NONE,
    }
}

/// Un plano `n·p + d = 0`: la distancia `−(n·o + d)/(n·dir)` en
/// `(0, limit)`, o [`NONE`]; `at` es `n·o + d`, ya calculado.
#[inline(always)]
fn plane_distance(n: Vector3, at: f64, d: Vector3, limit: f64) -> f64 {
    let toward = n.dot(d);
    if toward == 0.0 {
        return NONE;
    }
    let t = -at / toward;
    if t > 0.0 && t < limit { t } else { NONE }
}

/// Un objeto en el orden de la escena: `(esfera?, índice en su arreglo)`.
#[derive(Debug, Clone, Copy)]
struct Slot {
    sphere: bool,
    at: usize,
}

/// Cómo se calcula la sombra: lo que sale de multiplicar, en el orden de
/// la escena, la transmitancia de cada objeto que cruza el segmento, y
/// parar cuando el producto deja de ser positivo (`calculate_shadow` con el
/// `for_each_blocker` de la Práctica V).
#[derive(Debug, Clone)]
enum Shadows {
    /// Todas las transmitancias en [0, 1]: el producto no sale de [0, 1],
    /// y un objeto opaco lo deja en cero (la luz no llega, el orden no
    /// importa). Se buscan primero los opacos, y se para en el primero; el
    /// producto de los transparentes va en su orden.
    Simple {
        opaque_spheres: Vec<Block>,
        opaque_planes: Vec<usize>,
        clear: Vec<Slot>,
    },
    /// Alguna transmitancia fuera de [0, 1] (con aviso al leerla): todos
    /// los objetos en su orden, como la Práctica VI.
    Ordered,
}

/// El choque más cercano: la distancia, el objeto en la numeración de la
/// escena y dónde está en su arreglo.
#[derive(Debug, Clone, Copy)]
struct Nearest {
    t: f64,
    object: usize,
    slot: Slot,
}

/// Una escena de la tesis lista para renderizar: el trazador del programa
/// final (Whitted con sobremuestreo) para escenas con sólo esferas, planos,
/// luces puntuales y ambientales, sin mallas ni texturas. Ver
/// [`CompiledScene::compile`].
#[derive(Debug, Clone)]
pub struct CompiledScene {
    camera: Camera,
    depth: u32,
    oversampling: u32,
    materials: Vec<Material>,
    lights: Vec<practica6_luces::Light>,
    /// Las esferas, en el orden de la escena, de cuatro en cuatro.
    blocks: Vec<Block>,
    /// `f` y `f·f` de cada bloque desde el ojo.
    from_eye: Vec<Offsets>,
    /// Centro, material y número de objeto de cada esfera.
    centers: Vec<Vector3>,
    sphere_material: Vec<usize>,
    sphere_object: Vec<usize>,
    /// Normal, término `d`, material y número de objeto de cada plano, y
    /// `n·ojo + d`.
    plane_normal: Vec<Vector3>,
    plane_offset: Vec<f64>,
    plane_material: Vec<usize>,
    plane_object: Vec<usize>,
    plane_from_eye: Vec<f64>,
    /// Todos los objetos en el orden de la escena.
    order: Vec<Slot>,
    shadows: Shadows,
    /// La escena para trazar las muestras de cada píxel de cuatro en
    /// cuatro, si no tiene transparencias y sobremuestrea.
    packets: Option<paquetes::Packets>,
}

/// Los bloques de cuatro de estas esferas `(centro, r²)`.
fn blocks_of(spheres: &[(Vector3, f64)]) -> Vec<Block> {
    spheres
        .chunks(LANES)
        .map(|chunk| {
            let mut lanes = [[0.0; LANES]; 4];
            for (k, (c, r2)) in chunk.iter().enumerate() {
                [lanes[0][k], lanes[1][k], lanes[2][k], lanes[3][k]] = [c.x, c.y, c.z, *r2];
            }
            Block {
                cx: f64x4::from(lanes[0]),
                cy: f64x4::from(lanes[1]),
                cz: f64x4::from(lanes[2]),
                r2: f64x4::from(lanes[3]),
                live: (1 << chunk.len()) - 1,
            }
        })
        .collect()
}

impl CompiledScene {
    /// La escena `scene` del programa final compilada, si sólo tiene lo de
    /// la tesis: esferas y planos (menos de
    /// [`BVH_THRESHOLD`] esferas: con más, el programa usa la BVH), luces,
    /// materiales, cámara, `depth` y `oversampling`. `None` si tiene
    /// objetos añadidos (triángulos, mallas, los de otra crate), texturas o
    /// un objeto con un material que no existe: el programa sigue entonces
    /// por el camino general.
    pub fn compile(scene: &tema2_texturas::Scene) -> Option<CompiledScene> {
        if !scene.shapes.is_empty() || !scene.textures.is_empty() {
            return None;
        }
        let materials = scene.materials.clone();
        let objects: &[Object] = &scene.objects;
        let spheres = objects
            .iter()
            .filter(|o| matches!(o, Object::Sphere(_)))
            .count();
        if spheres >= BVH_THRESHOLD {
            return None;
        }
        let eye = scene.camera.position;
        let mut out = CompiledScene {
            camera: scene.camera,
            depth: scene.depth,
            oversampling: scene.oversampling,
            materials,
            lights: scene.lights.clone(),
            blocks: Vec::new(),
            from_eye: Vec::new(),
            centers: Vec::new(),
            sphere_material: Vec::new(),
            sphere_object: Vec::new(),
            plane_normal: Vec::new(),
            plane_offset: Vec::new(),
            plane_material: Vec::new(),
            plane_object: Vec::new(),
            plane_from_eye: Vec::new(),
            order: Vec::new(),
            shadows: Shadows::Ordered,
            packets: None,
        };
        let mut all = Vec::new();
        let mut opaque = Vec::new();
        let (mut opaque_planes, mut clear) = (Vec::new(), Vec::new());
        let mut simple = true;
        for (i, o) in objects.iter().enumerate() {
            let (material, slot) = match o {
                Object::Sphere(s) => {
                    all.push((s.center, s.radius * s.radius));
                    out.centers.push(s.center);
                    out.sphere_material.push(s.material);
                    out.sphere_object.push(i);
                    let slot = Slot {
                        sphere: true,
                        at: out.centers.len() - 1,
                    };
                    (s.material, slot)
                }
                Object::Plane(p) => {
                    out.plane_normal.push(p.normal);
                    out.plane_offset.push(p.distance);
                    out.plane_material.push(p.material);
                    out.plane_object.push(i);
                    out.plane_from_eye.push(p.normal.dot(eye) + p.distance);
                    let slot = Slot {
                        sphere: false,
                        at: out.plane_normal.len() - 1,
                    };
                    (p.material, slot)
                }
            };
            let transmit = out.materials.get(material)?.transmit;
            out.order.push(slot);
            if !(0.0..=1.0).contains(&transmit) {
                simple = false;
            } else if transmit == 0.0 {
                match o {
                    Object::Sphere(s) => opaque.push((s.center, s.radius * s.radius)),
                    Object::Plane(_) => opaque_planes.push(slot.at),
                }
            } else {
                clear.push(slot);
            }
        }
        out.blocks = blocks_of(&all);
        out.from_eye = out.blocks.iter().map(|b| b.offsets(eye)).collect();
        if simple {
            out.shadows = Shadows::Simple {
                opaque_spheres: blocks_of(&opaque),
                opaque_planes,
                clear,
            };
        }
        out.packets = paquetes::Packets::compile(scene, &out.materials);
        Some(out)
    }

    /// `true` si `render_pixel` traza las muestras de cada píxel en
    /// paquetes de cuatro (escena sin transparencias, con sobremuestreo).
    pub fn traces_in_packets(&self) -> bool {
        self.packets.is_some()
    }

    /// El choque más cercano del rayo `(o, d)` en `(0, limit)`: la menor
    /// distancia y, a la misma distancia, el objeto que va antes en la
    /// escena (la fuerza bruta de la Práctica V, que sólo acepta lo
    /// estrictamente más cercano). `eye`: el rayo sale del ojo.
    #[inline(always)]
    fn nearest(&self, o: Vector3, d: Vector3, limit: f64, eye: bool) -> Option<Nearest> {
        let mut best = Nearest {
            t: limit,
            object: 0,
            slot: Slot {
                sphere: true,
                at: usize::MAX,
            },
        };
        for (b, block) in self.blocks.iter().enumerate() {
            let own;
            let s = if eye {
                &self.from_eye[b]
            } else {
                own = block.offsets(o);
                &own
            };
            let left = block.survivors(s, d);
            for k in lanes(left.alive) {
                let t = left.distance(block, s, k, d, limit);
                if t < best.t {
                    let at = b * LANES + k;
                    best = Nearest {
                        t,
                        object: self.sphere_object[at],
                        slot: Slot { sphere: true, at },
                    };
                }
            }
        }
        for (p, &n) in self.plane_normal.iter().enumerate() {
            let at = if eye {
                self.plane_from_eye[p]
            } else {
                n.dot(o) + self.plane_offset[p]
            };
            let t = plane_distance(n, at, d, limit);
            let object = self.plane_object[p];
            // Un empate con una esfera lo gana el que va antes en la escena.
            if t < best.t || (t == best.t && object < best.object) {
                best = Nearest {
                    t,
                    object,
                    slot: Slot {
                        sphere: false,
                        at: p,
                    },
                };
            }
        }
        (best.slot.at != usize::MAX).then_some(best)
    }

    /// La distancia del rayo `(o, d)` al objeto `slot`, o [`NONE`].
    fn distance_to(&self, slot: Slot, o: Vector3, d: Vector3, limit: f64) -> f64 {
        if slot.sphere {
            let (block, k) = (&self.blocks[slot.at / LANES], slot.at % LANES);
            let s = block.offsets(o);
            let left = block.survivors(&s, d);
            if left.alive >> k & 1 == 0 {
                return NONE;
            }
            left.distance(block, &s, k, d, limit)
        } else {
            let n = self.plane_normal[slot.at];
            plane_distance(n, n.dot(o) + self.plane_offset[slot.at], d, limit)
        }
    }

    /// El material de un objeto.
    fn material_of(&self, slot: Slot) -> usize {
        if slot.sphere {
            self.sphere_material[slot.at]
        } else {
            self.plane_material[slot.at]
        }
    }

    /// La fracción de la luz en `light` que llega a `origin`
    /// (`calculate_shadow` de la Práctica VI).
    #[inline(always)]
    fn shadow(&self, origin: Vector3, light: Vector3) -> f64 {
        let to_light = light - origin;
        let limit = to_light.module();
        let d = to_light / limit;
        let product = |slots: &[Slot]| {
            let mut shadow = 1.0;
            for &slot in slots {
                if self.distance_to(slot, origin, d, limit) != NONE {
                    shadow *= self.materials[self.material_of(slot)].transmit;
                    if shadow.is_nan() || shadow <= 0.0 {
                        break;
                    }
                }
            }
            shadow
        };
        match &self.shadows {
            Shadows::Simple {
                opaque_spheres,
                opaque_planes,
                clear,
            } => {
                for block in opaque_spheres {
                    let s = block.offsets(origin);
                    let left = block.survivors(&s, d);
                    for k in lanes(left.alive) {
                        if left.distance(block, &s, k, d, limit) != NONE {
                            return 0.0;
                        }
                    }
                }
                for &p in opaque_planes {
                    let n = self.plane_normal[p];
                    let at = n.dot(origin) + self.plane_offset[p];
                    if plane_distance(n, at, d, limit) != NONE {
                        return 0.0;
                    }
                }
                product(clear)
            }
            Shadows::Ordered => product(&self.order),
        }
    }

    /// El color que trae el rayo `(o, d)` que lleva `depth` rebotes, y su
    /// choque: Phong (Práctica VII) más el reflejo y la refracción
    /// (Práctica VIII), con las mismas cuentas en el mismo orden.
    fn radiance(
        &self,
        o: Vector3,
        d: Vector3,
        limit: f64,
        depth: u32,
        eye: bool,
    ) -> (Color, Option<Nearest>) {
        let Some(near) = self.nearest(o, d, limit, eye) else {
            return (Color::BLACK, None);
        };
        let t = near.t;
        let point = o + d * t;
        let (normal, material) = if near.slot.sphere {
            let at = near.slot.at;
            (
                (point - self.centers[at]).normalize(),
                self.sphere_material[at],
            )
        } else {
            let at = near.slot.at;
            (self.plane_normal[at], self.plane_material[at])
        };
        let m = &self.materials[material];
        let facing = if normal.dot(d) > 0.0 { -normal } else { normal };
        let view = -d;
        let lift = OFFSET_SCALE * (point.max_abs() + t);
        let away = |toward: Vector3| {
            if normal.dot(toward) >= 0.0 {
                point + normal * lift
            } else {
                point - normal * lift
            }
        };
        let origin = away(view);
        let mut color = Color::BLACK;
        let lit = m.diffuse != 0.0 || m.specular != 0.0;
        for light in &self.lights {
            if light.kind == LightType::Ambient {
                color += light.color * m.color;
                continue;
            }
            if !lit {
                continue;
            }
            let l = (light.position - point).normalize();
            let cos = facing.dot(l);
            if cos.is_nan() || cos <= 0.0 {
                continue;
            }
            let shadow = self.shadow(origin, light.position);
            if shadow == 0.0 {
                continue;
            }
            if m.diffuse > 0.0 {
                color += light.color * m.color * (m.diffuse * cos * shadow);
            }
            if m.specular > 0.0 {
                let rv = (facing * (2.0 * cos) - l).dot(view);
                if rv > 0.0 {
                    color += light.color * (m.specular * rv.powf(m.shininess) * shadow);
                }
            }
        }
        if depth >= self.depth {
            return (color, Some(near));
        }
        let bounce = |direction: Vector3| {
            let unit = direction.normalize();
            self.radiance(away(direction), unit, f64::INFINITY, depth + 1, false)
                .0
        };
        if m.reflect > 0.0 {
            color += bounce(reflect(d, facing)) * m.reflect;
        }
        if m.transmit > 0.0 {
            let direction = refract(d, normal, m.ior).unwrap_or_else(|| reflect(d, facing));
            color += bounce(direction) * m.transmit;
        }
        (color, Some(near))
    }
}

impl Raytracer for CompiledScene {
    fn camera(&self) -> &Camera {
        &self.camera
    }

    /// El color del rayo, como el `trace` de Whitted sobre el mundo del
    /// programa final: respeta `ray.distance` como límite y, si toca algo,
    /// deja en el rayo la distancia y el objeto.
    fn trace(&self, ray: &mut Ray, depth: u32) -> Color {
        let eye = ray.origin.x.to_bits() == self.camera.position.x.to_bits()
            && ray.origin.y.to_bits() == self.camera.position.y.to_bits()
            && ray.origin.z.to_bits() == self.camera.position.z.to_bits();
        let (color, near) = self.radiance(ray.origin, ray.direction, ray.distance, depth, eye);
        if let Some(near) = near {
            ray.distance = near.t;
            ray.object = Some(near.object);
        }
        color
    }

    /// El promedio de las N×N muestras del píxel, en el orden de la
    /// Práctica IX (columna de subceldas por columna).
    fn render_pixel(&self, x: usize, y: usize) -> Color {
        if let Some(packets) = &self.packets {
            return self.render_pixel_in_packets(packets, x, y);
        }
        let n = self.oversampling.max(1);
        let step = 1.0 / f64::from(n);
        let cam = &self.camera;
        let mut sum = Color::BLACK;
        for i in 0..n {
            let sx = x as f64 + (f64::from(i) + 0.5) * step;
            let across = cam.vhor * sx;
            for j in 0..n {
                let sy = y as f64 + (f64::from(j) + 0.5) * step;
                let d = (across + cam.vver * sy + cam.vp).normalize();
                sum += self.radiance(cam.position, d, f64::INFINITY, 0, true).0;
            }
        }
        let n = f64::from(n);
        sum / (n * n)
    }
}
