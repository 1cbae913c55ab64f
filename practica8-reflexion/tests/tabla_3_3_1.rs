//! Tabla 3.3.1 de la tesis: «Reflexión y refracción — archivo de la escena →
//! imagen donde se vea el fenómeno». La tesis no da ningún valor esperado
//! (fe de erratas VIII-12); los de aquí son los de la fe de erratas, §9,
//! recalculados en doble precisión:
//!
//! | Caso | Entrada | Correcto | Tesis (ANEXO) |
//! |---|---|---|---|
//! | reflexión | d = (1,−1,0)/√2, n = (0,1,0) | (0.707107, 0.707107, 0) | igual |
//! | aire → vidrio, ior 1.5, 45° | la misma d | T = (0.471405, −0.881917, 0), θt = 28.1255° | no es unitario (VIII-3) |
//! | vidrio → aire, 45° | d = (1,1,0)/√2 | reflexión total interna | √ de un negativo (VIII-4) |
//! | ángulo crítico, ior 1.5 | | 41.8103° | — |
//! | S5b, ior 1.1, 28.96° | cámara (5,5,5), esfera (1,0,1) r 1 | θt = 26.12°, \|T\| = 1 | 19.02°, \|dir\| = 1.486 (VIII-1…3) |
//! | salida de la esfera | el rayo refractado de S5b | t = 2.0, 1.7958, 1.8020 | no choca (V-3, VIII-5) |
//! | `depth N` | dos espejos enfrentados | N rebotes | N − 1 (VIII-9) |
//!
//! Y la imagen: la escena de la Fig. 3.5.4 (`escenas/proyecto2-figura-3.5.4.txt`)
//! renderizada con [`Whitted`], comparada con `tests/golden/figura-3.5.4.png`.

use std::cell::RefCell;
use std::path::Path;

use approx::assert_abs_diff_eq;
use practica8_reflexion::golden::check_golden;
use practica8_reflexion::{
    Camera, Color, DEFAULT_DEPTH, Hit, Intersect, LitScene, Loaded, MAX_DEPTH, Material, Ray,
    Raytracer, Scene, Sphere, Vector3, Whitted, World, offset_point, parse_scene, practica4,
    reflect, refract,
};
use proptest::prelude::*;

fn v(x: f64, y: f64, z: f64) -> Vector3 {
    Vector3::new(x, y, z)
}

/// El ángulo, en grados, entre dos vectores unitarios.
fn angle(a: Vector3, b: Vector3) -> f64 {
    a.dot(b).clamp(-1.0, 1.0).acos().to_degrees()
}

/// El seno del ángulo entre dos vectores unitarios: |a × b|.
fn sin_between(a: Vector3, b: Vector3) -> f64 {
    a.cross(b).module()
}

/// Una dirección unitaria que forma el ángulo `degrees` con −n, en el plano xy,
/// hacia +x. Con n = (0,1,0) es un rayo que baja hacia el plano y = 0.
fn incident(degrees: f64) -> Vector3 {
    let a = degrees.to_radians();
    v(a.sin(), -a.cos(), 0.0)
}

const N: Vector3 = Vector3::Y;

fn load<S: practica8_reflexion::SceneKeywords>(text: &str) -> Loaded<S> {
    parse_scene::<S>(text, "t.txt").unwrap_or_else(|e| panic!("la escena de prueba no carga: {e}"))
}

fn error(text: &str) -> String {
    match parse_scene::<Scene>(text, "t.txt") {
        Ok(_) => panic!("la escena debía dar error:\n{text}"),
        Err(e) => e.to_string(),
    }
}

// ---------------------------------------------------------------------------
// Reflexión

#[test]
#[allow(clippy::approx_constant)] // 0.707107 es el valor impreso en la fe de erratas (1/√2 a 6 decimales)
fn reflejo_a_45_grados() {
    let d = v(1.0, -1.0, 0.0).normalize();
    let r = reflect(d, N);
    assert_abs_diff_eq!(r, v(0.707107, 0.707107, 0.0), epsilon = 1e-6);
    // No importa de qué lado se dé la normal.
    assert_abs_diff_eq!(reflect(d, -N), r, epsilon = 1e-15);
    // Ángulo de reflexión = ángulo de incidencia (45°).
    assert_abs_diff_eq!(angle(r, N), 45.0, epsilon = 1e-9);
}

// ---------------------------------------------------------------------------
// Refracción: los vectores de la fe de erratas, §9.2

#[test]
fn refraccion_aire_vidrio_a_45_grados() {
    let d = incident(45.0);
    let t = refract(d, N, 1.5).expect("del aire al vidrio siempre hay refracción");
    assert_abs_diff_eq!(t, v(0.471405, -0.881917, 0.0), epsilon = 1e-6);
    assert_abs_diff_eq!(t.module(), 1.0, epsilon = 1e-15);
    let theta_t = angle(t, -N);
    assert_abs_diff_eq!(theta_t, 28.1255, epsilon = 1e-4);
    // Snell: 1·sen 45° = 1.5·sen θt.
    assert_abs_diff_eq!(
        45f64.to_radians().sin(),
        1.5 * theta_t.to_radians().sin(),
        epsilon = 1e-15
    );
}

#[test]
fn vidrio_aire_a_45_grados_es_reflexion_total() {
    // El rayo va por dentro del vidrio hacia fuera: d·n > 0 (n es la normal exterior).
    let d = v(1.0, 1.0, 0.0).normalize();
    assert_eq!(refract(d, N, 1.5), None);
}

#[test]
fn angulo_critico_del_vidrio_41_8103() {
    let critical = (1.0f64 / 1.5).asin().to_degrees();
    assert_abs_diff_eq!(critical, 41.8103, epsilon = 1e-4);
    let leaving = |degrees: f64| -incident(degrees); // d·n > 0: sale del vidrio
    // Justo por debajo: refracta casi rasante (θt cerca de 90°).
    let below =
        refract(leaving(critical - 1e-3), N, 1.5).expect("por debajo del ángulo crítico refracta");
    assert!(angle(below, N) > 89.0, "θt = {}", angle(below, N));
    assert_abs_diff_eq!(below.module(), 1.0, epsilon = 1e-12);
    assert!(refract(leaving(41.81), N, 1.5).is_some());
    // Justo por encima: reflexión total interna.
    assert_eq!(refract(leaving(critical + 1e-3), N, 1.5), None);
    assert_eq!(refract(leaving(41.811), N, 1.5), None);
    assert_eq!(refract(leaving(89.9), N, 1.5), None);
}

/// La refracción del ANEXO (L4388–L4414) tal como está impresa, con sus tres
/// erratas, para comparar: `incident` sin normalizar (longitud = distancia
/// recorrida), `rn` calculado antes de normalizar (VIII-2), `n1*n1/n2*n2` que
/// vale n1² (VIII-1) y sin η en el término de la dirección (VIII-3).
fn refract_anexo(incident: Vector3, normal: Vector3, ior: f64) -> Vector3 {
    let rn = normal.dot(-incident);
    let incident = incident.normalize();
    let (n1, n2, normal, rn) = if normal.dot(incident) > 0.0 {
        (ior, 1.0, -normal, -rn)
    } else {
        (1.0, ior, normal, rn)
    };
    let par_sqrt = (1.0 - (n1 * n1 / n2 * n2) * (1.0 - rn * rn)).sqrt();
    incident + (normal * rn) * (n1 / n2) - normal * par_sqrt
}

/// Escena S5b (Fig. 3.5.4): la esfera verde de vidrio (ior 1.1) de centro
/// (1, 0, 1) y radio 1, vista desde la cámara en (5, 5, 5).
const EYE: Vector3 = Vector3::new(5.0, 5.0, 5.0);
const CENTRE: Vector3 = Vector3::new(1.0, 0.0, 1.0);

/// El choque del rayo que sale del ojo hacia `CENTRE + aim` con la esfera S5b.
fn s5b_hit(aim: Vector3) -> (Ray, Hit) {
    let sphere = Sphere::new(0, CENTRE, 1.0).unwrap();
    let ray = Ray::new(EYE, CENTRE + aim - EYE);
    let t = sphere.intersect(&ray).expect("el rayo apunta a la esfera");
    let point = ray.point_at(t);
    let hit = Hit::new(t, point, (point - CENTRE).normalize(), 0, 0);
    (ray, hit)
}

#[test]
fn s5b_refraccion_a_28_96_grados() {
    // Fe de erratas §9.2, tabla «Measured», fila del desvío (0, 0, 0.55).
    let (ray, hit) = s5b_hit(v(0.0, 0.0, 0.55));
    let theta_i = angle(-ray.direction, hit.normal);
    assert_abs_diff_eq!(theta_i, 28.96, epsilon = 0.005);
    let t = refract(ray.direction, hit.normal, 1.1).unwrap();
    assert_abs_diff_eq!(t.module(), 1.0, epsilon = 1e-15);
    let theta_t = angle(t, -hit.normal);
    // Snell: sen θt = sen θi / 1.1. Con θi = 28.9595° sale 26.1150°; la fe de
    // erratas imprime 26.12° porque parte de θi ya redondeado a 28.96°
    // (asen(sen 28.96° / 1.1) = 26.1154°).
    assert_abs_diff_eq!(theta_t, 26.1150, epsilon = 1e-4);
    assert_abs_diff_eq!(theta_t, 26.12, epsilon = 0.006);
    let from_rounded = (28.96f64.to_radians().sin() / 1.1).asin().to_degrees();
    assert_abs_diff_eq!(from_rounded, 26.1154, epsilon = 1e-4);

    // Lo que calcula la tesis con el mismo rayo: 19.02° y una dirección de
    // longitud 1.486 (fe de erratas VIII-1, VIII-2, VIII-3).
    let anexo = refract_anexo(hit.point - ray.origin, hit.normal, 1.1);
    assert_abs_diff_eq!(
        angle(anexo.normalize(), -hit.normal),
        19.02,
        epsilon = 0.005
    );
    assert_abs_diff_eq!(anexo.module(), 1.486, epsilon = 5e-4);
}

#[test]
fn s5b_las_otras_dos_filas() {
    // Al centro: incidencia normal, no se desvía.
    let (ray, hit) = s5b_hit(Vector3::ZERO);
    assert_abs_diff_eq!(angle(-ray.direction, hit.normal), 0.0, epsilon = 1e-6);
    let t = refract(ray.direction, hit.normal, 1.1).unwrap();
    assert_abs_diff_eq!(t, ray.direction, epsilon = 1e-12);
    // La tesis: |dir| = 1.595.
    let anexo = refract_anexo(hit.point - ray.origin, hit.normal, 1.1);
    assert_abs_diff_eq!(anexo.module(), 1.595, epsilon = 5e-4);

    // Desvío (0.5, 0, 0.45): 28.50° → 25.71° (la tesis: 18.69°, |dir| = 1.489).
    let (ray, hit) = s5b_hit(v(0.5, 0.0, 0.45));
    assert_abs_diff_eq!(angle(-ray.direction, hit.normal), 28.50, epsilon = 0.005);
    let t = refract(ray.direction, hit.normal, 1.1).unwrap();
    assert_abs_diff_eq!(t.module(), 1.0, epsilon = 1e-15);
    assert_abs_diff_eq!(angle(t, -hit.normal), 25.71, epsilon = 0.005);
    let anexo = refract_anexo(hit.point - ray.origin, hit.normal, 1.1);
    assert_abs_diff_eq!(
        angle(anexo.normalize(), -hit.normal),
        18.69,
        epsilon = 0.005
    );
    assert_abs_diff_eq!(anexo.module(), 1.489, epsilon = 5e-4);
}

#[test]
fn precedencia_n1_entre_n2_al_cuadrado() {
    // Fe de erratas VIII-1: la tesis escribe `n1*n1/n2*n2`, que es
    // ((n1·n1)/n2)·n2 = n1². El factor correcto es η² = (n1/n2)², y se ve en
    // el ángulo refractado: sen²θt / sen²θi = η².
    //
    // | n1 → n2  | ANEXO | correcto |
    // |----------|-------|----------|
    // | 1 → 1.1  | 1.0   | 0.8264   |
    // | 1.1 → 1  | 1.21  | 1.21     |
    // | 1 → 1.5  | 1.0   | 0.4444   |
    // | 1 → 0.4  | 1.0   | 6.25     |
    let rows = [
        // (n1, n2, ior del objeto, ¿entra?, ANEXO, correcto)
        (1.0, 1.1, 1.1, true, 1.0, 0.8264),
        (1.1, 1.0, 1.1, false, 1.21, 1.21),
        (1.0, 1.5, 1.5, true, 1.0, 0.4444),
        (1.0, 0.4, 0.4, true, 1.0, 6.25),
    ];
    for (n1, n2, ior, entering, anexo, correct) in rows {
        let thesis: f64 = n1 * n1 / n2 * n2;
        assert_abs_diff_eq!(thesis, anexo, epsilon = 1e-12);
        assert_abs_diff_eq!((n1 / n2) * (n1 / n2), correct, epsilon = 1e-4);
        // 10°: por debajo de cualquier ángulo crítico de la tabla (23.6° para 1 → 0.4).
        let d = if entering {
            incident(10.0)
        } else {
            -incident(10.0)
        };
        let t = refract(d, N, ior).unwrap_or_else(|| panic!("{n1} → {n2} a 10° refracta"));
        let ratio = (sin_between(t, N) / sin_between(d, N)).powi(2);
        assert_abs_diff_eq!(ratio, correct, epsilon = 1e-4);
    }
}

#[test]
fn direccion_casi_unitaria_en_incidencia_normal_no_da_nan() {
    // Notas de estabilidad, riesgo 5: |n·d| > 1 por un ulp.
    let one_plus = 1.0 + f64::EPSILON;
    for (d, ior) in [
        (v(0.0, -one_plus, 0.0), 1.5),
        (v(0.0, one_plus, 0.0), 1.5),
        (v(0.0, -one_plus, 0.0), 0.4),
    ] {
        let t = refract(d, N, ior).expect("en incidencia normal siempre refracta");
        assert!(t.is_finite(), "{t}");
        assert_abs_diff_eq!(t, d, epsilon = 1e-12);
    }
}

// ---------------------------------------------------------------------------
// El rayo refractado sale por el otro lado de la esfera (V-3, VIII-5)

#[test]
fn el_rayo_refractado_sale_por_el_lado_opuesto() {
    // Fe de erratas §9.2: las distancias de salida correctas son 2.0, 1.7958
    // y 1.8020 (la cuerda 2·r·cos θt); en la tesis el rayo no choca.
    let sphere = Sphere::new(0, CENTRE, 1.0).unwrap();
    for (aim, exit) in [
        (Vector3::ZERO, 2.0),
        (v(0.0, 0.0, 0.55), 1.7958),
        (v(0.5, 0.0, 0.45), 1.8020),
    ] {
        let (ray, hit) = s5b_hit(aim);
        let t = refract(ray.direction, hit.normal, 1.1).unwrap();
        let inside = Ray::new(offset_point(&hit, t), t);
        assert!(
            (inside.origin - CENTRE).module() < 1.0,
            "el origen queda dentro"
        );
        let s = sphere
            .intersect(&inside)
            .expect("desde dentro se encuentra la salida");
        assert_abs_diff_eq!(s, exit, epsilon = 1e-4);
        let out = inside.point_at(s);
        assert_abs_diff_eq!((out - CENTRE).module(), 1.0, epsilon = 1e-12);
        // La salida está del otro lado: más lejos del ojo que la entrada.
        assert!((out - EYE).module() > (hit.point - EYE).module() + 1.0);
        // Y el rayo que sale vuelve a cumplir Snell, de 26.1° a 28.96°.
        let normal = (out - CENTRE).normalize();
        let exit_dir = refract(t, normal, 1.1).expect("sale al aire");
        assert_abs_diff_eq!(
            angle(exit_dir, normal),
            angle(-ray.direction, hit.normal),
            epsilon = 1e-6
        );
    }
}

/// Un `World` que apunta cada búsqueda del objeto más cercano: el rayo con el
/// que se llamó y lo que encontró. Las sombras (`for_each_blocker`) no cuentan.
struct Recorder<'a> {
    scene: &'a practica4::Scene,
    log: RefCell<Vec<(Ray, Option<Hit>)>>,
}

impl<'a> Recorder<'a> {
    fn new(scene: &'a practica4::Scene) -> Recorder<'a> {
        Recorder {
            scene,
            log: RefCell::new(Vec::new()),
        }
    }

    fn take(&self) -> Vec<(Ray, Option<Hit>)> {
        std::mem::take(&mut self.log.borrow_mut())
    }
}

impl World for Recorder<'_> {
    fn materials(&self) -> &[Material] {
        &self.scene.materials
    }

    fn closest_hit(&self, ray: &mut Ray) -> Option<Hit> {
        let start = *ray;
        let hit = self.scene.closest_hit(ray);
        self.log.borrow_mut().push((start, hit));
        hit
    }

    fn for_each_blocker(&self, ray: &Ray, visit: &mut dyn FnMut(usize) -> bool) {
        self.scene.for_each_blocker(ray, visit);
    }
}

/// El trazador de Whitted de `scene` sobre el `Recorder`, con otra profundidad.
fn whitted<'a>(scene: &'a Scene, world: &'a Recorder<'a>, depth: u32) -> Whitted<'a, Recorder<'a>> {
    Whitted {
        lit: LitScene {
            world,
            lights: &scene.lights,
            camera: &scene.camera,
        },
        depth,
        min_weight: 0.0,
    }
}

/// Una esfera de vidrio transparente (transmit 1, ior 1.5, sin reflejo), sola.
const GLASS: &str = "\
image_size 1 1
camera_position 5 5 5
camera_look 1 0 1
light ambient 0 0 0 0.2 0.2 0.2
material 1 1 1 0 0 1 0 1 1.5
sphere 0 1 0 1 1
";

#[test]
fn whitted_atraviesa_la_esfera_de_vidrio() {
    let scene = load::<Scene>(GLASS).scene;
    let rec = Recorder::new(&scene);
    let tracer = whitted(&scene, &rec, 3);
    for aim in [Vector3::ZERO, v(0.0, 0.0, 0.55), v(0.5, 0.0, 0.45)] {
        let (primary, entry) = s5b_hit(aim);
        let mut ray = primary;
        tracer.trace(&mut ray, 0);
        let log = rec.take();
        assert_eq!(
            log.len(),
            3,
            "entrada, salida y el rayo que se va: {log:#?}"
        );
        // 1. El rayo primario choca por fuera.
        let first = log[0].1.expect("el primario choca");
        assert_abs_diff_eq!(first.point, entry.point, epsilon = 1e-12);
        // 2. El refractado sale de dentro y choca con la cara opuesta.
        let (inside, exit) = log[1];
        let exit = exit.expect("el refractado encuentra la salida (V-3)");
        assert!((inside.origin - CENTRE).module() < 1.0);
        let t = refract(primary.direction, entry.normal, 1.5).unwrap();
        assert_abs_diff_eq!(inside.direction, t, epsilon = 1e-12);
        assert_eq!(exit.object, 0);
        assert_abs_diff_eq!((exit.point - CENTRE).module(), 1.0, epsilon = 1e-12);
        let chord = 2.0 * angle(t, -entry.normal).to_radians().cos();
        // (El origen está apartado de la superficie unas 1e-8 unidades.)
        assert_abs_diff_eq!(exit.distance, chord, epsilon = 1e-7);
        // 3. Sale al aire, por fuera de la esfera, y no choca con nada más.
        let (out, nothing) = log[2];
        assert!((out.origin - CENTRE).module() > 1.0);
        assert!(
            out.direction.dot(exit.normal) > 0.0,
            "se aleja de la esfera"
        );
        assert_eq!(nothing, None);
        // Una esfera es simétrica: sale con el mismo ángulo con que entró.
        assert_abs_diff_eq!(
            angle(out.direction, exit.normal),
            angle(-primary.direction, entry.normal),
            epsilon = 1e-6
        );
    }
}

#[test]
fn whitted_sin_refraccion_posible_refleja() {
    // Un rayo rasante dentro de la esfera de vidrio: reflexión total interna,
    // la luz transmitida se refleja y el rayo sigue dentro.
    let scene = load::<Scene>(GLASS).scene;
    let rec = Recorder::new(&scene);
    let tracer = whitted(&scene, &rec, 2);
    // Desde dentro, hacia +x: choca con la normal (0.6, 0, −0.8), a 53.13°
    // (más que el ángulo crítico, 41.8°), y cada reflejo conserva el ángulo.
    let start = CENTRE + v(0.0, 0.0, -0.8);
    let mut ray = Ray::new(start, v(1.0, 0.0, 0.0));
    tracer.trace(&mut ray, 0);
    let log = rec.take();
    assert_eq!(log.len(), 3);
    for (ray, hit) in &log[1..] {
        assert!((ray.origin - CENTRE).module() < 1.0, "el rayo sigue dentro");
        assert!(hit.is_some());
    }
}

// ---------------------------------------------------------------------------
// `depth` (fe de erratas VIII-9)

/// Dos espejos enfrentados, x = −1 y x = 1, y la cámara entre ellos mirando
/// a +x con un píxel: el rayo primario choca de frente y cada rebote regresa
/// al otro espejo. Sólo luz ambiental 0.2, espejos blancos con reflect 0.5.
fn mirrors(depth: Option<&str>) -> String {
    format!(
        "image_size 1 1\n\
         camera_position 0 0 0\n\
         camera_look 1 0 0\n\
         light ambient 0 0 0 0.2 0.2 0.2\n\
         material 1 1 1 0 0 1 0.5 0 1\n\
         plane 0 1 0 0 1\n\
         plane 0 -1 0 0 1\n\
         {}\n",
        depth.map_or(String::new(), |d| format!("depth {d}"))
    )
}

#[test]
fn depth_n_permite_n_rebotes() {
    // | depth | choques | rebotes | tesis |
    // |-------|---------|---------|-------|
    // | 0     | 1       | 0       | 0     |
    // | 1     | 2       | 1       | 0     |
    // | 3     | 4       | 3       | 2     |
    // | N     | N + 1   | N       | N − 1 |
    for depth in [0u32, 1, 2, 3, 5, 10, MAX_DEPTH] {
        let scene = load::<Scene>(&mirrors(Some(&depth.to_string()))).scene;
        assert_eq!(scene.depth, depth);
        let rec = Recorder::new(&scene);
        let tracer = whitted(&scene, &rec, scene.depth);
        let color = tracer.render_pixel(0, 0);
        let log = rec.take();
        assert_eq!(
            log.len() as u32,
            depth + 1,
            "depth {depth}: el primario y {depth} rebotes"
        );
        for (i, (ray, hit)) in log.iter().enumerate() {
            let hit = hit.unwrap_or_else(|| panic!("depth {depth}: el rayo {i} choca"));
            // Primario hacia x = 1; luego alterna entre los dos espejos.
            let x = if i % 2 == 0 { 1.0 } else { -1.0 };
            assert_abs_diff_eq!(hit.point, v(x, 0.0, 0.0), epsilon = 1e-6);
            assert_abs_diff_eq!(ray.direction.x, x, epsilon = 1e-12);
        }
        // Cada rebote suma la luz ambiental del otro espejo, atenuada por 0.5:
        // 0.2·(1 + 0.5 + … + 0.5^N).
        let expected = 0.2 * (0..=depth).map(|k| 0.5f64.powi(k as i32)).sum::<f64>();
        assert_abs_diff_eq!(color, Color::gray(expected), epsilon = 1e-12);
        // Y `Whitted::new` lee la profundidad de la escena.
        assert_eq!(Whitted::new(&scene).depth, depth);
        assert_abs_diff_eq!(
            Whitted::new(&scene).render_pixel(0, 0),
            color,
            epsilon = 1e-15
        );
    }
}

#[test]
fn depth_por_omision_es_3() {
    assert_eq!(DEFAULT_DEPTH, 3);
    let scene = load::<Scene>(&mirrors(None)).scene;
    assert_eq!(scene.depth, 3);
    let rec = Recorder::new(&scene);
    whitted(&scene, &rec, scene.depth).render_pixel(0, 0);
    assert_eq!(rec.take().len(), 4, "el primario y 3 rebotes");
    assert_abs_diff_eq!(
        Whitted::new(&scene).render_pixel(0, 0),
        Color::gray(0.2 * 1.875),
        epsilon = 1e-12
    );
}

#[test]
fn depth_0_es_phong_sin_reflejos() {
    let scene = load::<Scene>(&mirrors(Some("0"))).scene;
    let w = Whitted::new(&scene);
    let p = practica8_reflexion::PhongShading::new(&scene);
    assert_eq!(w.render_pixel(0, 0), p.render_pixel(0, 0));
}

#[test]
fn depth_fuera_de_rango_es_error() {
    insta::assert_snapshot!("depth_negativo", error(&mirrors(Some("-1"))));
    insta::assert_snapshot!("depth_1000", error(&mirrors(Some("1000"))));
    insta::assert_snapshot!("depth_no_entero", error(&mirrors(Some("2.5"))));
    let past = (MAX_DEPTH + 1).to_string();
    assert!(error(&mirrors(Some(&past))).contains("la profundidad máxima es 64"));
    assert!(error(&mirrors(Some("3 4"))).contains("«depth» lleva 1 valor"));
}

// Los valores de `ior` y `reflect` se revisan al leer el material (Práctica IV):
// ver practica4-escena/tests/errores.rs.

// ---------------------------------------------------------------------------
// Propiedades, con entradas al azar

/// Una normal unitaria cualquiera.
fn normal() -> impl Strategy<Value = Vector3> {
    (0.0..std::f64::consts::TAU, -1.0..1.0f64).prop_map(|(phi, z)| {
        let s = (1.0 - z * z).sqrt();
        v(s * phi.cos(), s * phi.sin(), z)
    })
}

/// Una dirección unitaria a `theta` de −n (entra) o de n (sale), girada `phi`
/// alrededor de la normal.
fn direction(n: Vector3, theta: f64, phi: f64, leaving: bool) -> Vector3 {
    let helper = if n.x.abs() < 0.9 {
        Vector3::X
    } else {
        Vector3::Y
    };
    let u = n.cross(helper).normalize();
    let w = n.cross(u);
    let tangent = u * phi.cos() + w * phi.sin();
    let along = if leaving { n } else { -n };
    (along * theta.cos() + tangent * theta.sin()).normalize()
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Ningún ángulo (de 0° a 90°, de los dos lados) ni índice en [0.2, 3]
    /// da NaN; si no hay refracción es porque η·sen θ > 1 (reflexión total).
    /// Si la hay, |T| = 1, se cumple Snell y el rayo cruza la superficie.
    #[test]
    fn refract_cumple_snell_sin_nan(
        n in normal(), theta in 0.0..=std::f64::consts::FRAC_PI_2, phi in 0.0..std::f64::consts::TAU,
        leaving in any::<bool>(), ior in 0.2..=3.0f64,
    ) {
        let d = direction(n, theta, phi, leaving);
        // El lado lo decide el signo de n·d, como en `refract` (a 90° exactos
        // el rayo es rasante y cualquiera de los dos vale).
        let leaving = n.dot(d) > 0.0;
        let (n1, n2) = if leaving { (ior, 1.0) } else { (1.0, ior) };
        let sin_i = sin_between(d, n);
        match refract(d, n, ior) {
            None => prop_assert!(n1 / n2 * sin_i > 1.0 - 1e-12, "sin refracción con η·sen θ = {}", n1 / n2 * sin_i),
            Some(t) => {
                prop_assert!(t.is_finite(), "T = {t}");
                prop_assert!((t.module() - 1.0).abs() < 1e-12, "|T| = {}", t.module());
                let sin_t = sin_between(t, n);
                prop_assert!((n1 * sin_i - n2 * sin_t).abs() < 1e-12, "n1 sen θ1 − n2 sen θ2 = {:e}", n1 * sin_i - n2 * sin_t);
                // Pasa al otro lado: T·n tiene el signo de d·n.
                prop_assert!(t.dot(n) * d.dot(n) >= -1e-12);
                // T, d y n están en el mismo plano.
                prop_assert!(d.cross(n).dot(t).abs() < 1e-12);
            }
        }
    }

    /// Refractar de vuelta (−T, desde el otro lado) regresa −d.
    #[test]
    fn refractar_de_vuelta_regresa_el_rayo_incidente(
        n in normal(), theta in 0.0..=std::f64::consts::FRAC_PI_2, phi in 0.0..std::f64::consts::TAU,
        leaving in any::<bool>(), ior in 0.2..=3.0f64,
    ) {
        let d = direction(n, theta, phi, leaving);
        if let Some(t) = refract(d, n, ior) {
            // Cerca de 90° la vuelta está en el ángulo crítico y un ulp
            // decide si refracta: se deja fuera el último milésimo.
            prop_assume!(t.dot(n).abs() > 1e-3);
            let back = refract(-t, n, ior);
            prop_assert!(back.is_some(), "la vuelta refracta");
            let back = back.unwrap();
            prop_assert!((back + d).module() < 1e-9, "vuelta {back} ≠ −d = {}", -d);
        }
    }

    /// La reflexión conserva la longitud y el ángulo, y reflejar dos veces es
    /// no hacer nada.
    #[test]
    fn reflect_conserva_longitud_y_angulo(
        n in normal(), x in -10.0..10.0f64, y in -10.0..10.0f64, z in -10.0..10.0f64,
    ) {
        let d = v(x, y, z);
        let r = reflect(d, n);
        let size = d.module().max(1e-300);
        prop_assert!((r.module() - d.module()).abs() <= 1e-14 * size);
        prop_assert!((r.dot(n) + d.dot(n)).abs() <= 1e-14 * size);
        let tangent = |u: Vector3| u - n * u.dot(n);
        prop_assert!((tangent(r) - tangent(d)).module() <= 1e-14 * size);
        prop_assert!((reflect(r, n) - d).module() <= 1e-14 * size);
    }

    /// Con ior 1 la luz no se desvía, y en incidencia normal tampoco.
    #[test]
    fn sin_cambio_de_medio_no_hay_desvio(
        n in normal(), theta in 0.0..1.5f64, phi in 0.0..std::f64::consts::TAU,
        leaving in any::<bool>(), ior in 0.2..=3.0f64,
    ) {
        let d = direction(n, theta, phi, leaving);
        let same = refract(d, n, 1.0).unwrap();
        prop_assert!((same - d).module() < 1e-12);
        let straight = if leaving { n } else { -n };
        let t = refract(straight, n, ior).unwrap();
        prop_assert!((t - straight).module() < 1e-12);
    }
}

// ---------------------------------------------------------------------------
// La imagen: Fig. 3.5.4

const FIGURE_3_5_4: &str = concat!(
    env!("CARGO_MANIFEST_DIR"),
    "/../escenas/proyecto2-figura-3.5.4.txt"
);

#[test]
fn figura_3_5_4_reflexion_y_refraccion() {
    let text =
        std::fs::read_to_string(FIGURE_3_5_4).expect("falta escenas/proyecto2-figura-3.5.4.txt");
    // La escena no trae `oversampling` (que esta práctica todavía no
    // interpreta) ni `depth`: se usa la profundidad por omisión, 3.
    assert!(!text.contains("oversampling") && !text.contains("depth"));
    let loaded = load::<Scene>(&text);
    assert!(loaded.warnings.is_empty(), "{:?}", loaded.warnings);
    let scene = loaded.scene;
    assert_eq!(scene.depth, DEFAULT_DEPTH);
    let image = Whitted::new(&scene).render();
    assert_eq!((image.width, image.height), (512, 512));
    assert!(image.data.iter().all(|c| c.is_finite()), "ningún píxel NaN");

    // Lo que se ve en la figura: las esferas rojas reflejan (depth > 0 cambia
    // la imagen) y las verdes dejan ver lo que hay detrás.
    let phong = practica8_reflexion::PhongShading::new(&scene).render();
    let changed = image
        .data
        .iter()
        .zip(&phong.data)
        .filter(|(a, b)| a.to_rgb8() != b.to_rgb8())
        .count();
    assert!(
        changed > image.data.len() / 20,
        "reflejos y refracción cambian {changed} píxeles"
    );

    let golden = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/golden/figura-3.5.4.png");
    check_golden(&image, &golden).unwrap();
}

#[test]
fn el_trazador_usa_la_camara_de_la_escena() {
    let scene = load::<Scene>(GLASS).scene;
    let w = Whitted::new(&scene);
    let camera: &Camera = w.camera();
    assert_eq!(camera, &scene.camera);
    assert_eq!(w.lit.lights.len(), 1);
    assert!(std::ptr::eq(w.lit.world, scene.world()));
}
