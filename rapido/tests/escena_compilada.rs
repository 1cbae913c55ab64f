//! Ley: la escena compilada da, bit por bit, los colores del trazador del
//! programa final (`Oversampled<Whitted<FinalWorld>>`) en escenas de la
//! tesis al azar: esferas y planos (en una rejilla de medios enteros, para
//! que haya empates exactos), materiales reflejantes y transparentes (y
//! transmitancias fuera de [0, 1]), luces puntuales y ambientales en
//! cualquier orden, `depth` de 0 a 6 y `oversampling` de 1 a 3; y, aparte,
//! escenas sin transparencias con `oversampling` 2 o 3, las que se trazan
//! en paquetes. Y una escena con una malla o una textura no se compila.

use practica4_escena::parse_scene;
use practica5_trazado::{Ray, Raytracer};
use practica9_oversampling::Oversampled;
use proptest::prelude::*;
use rapido::CompiledScene;
use tema1_mallas::MeshWorld;
use tema2_texturas::{Scene, Textured};
use tema4_estructuras::StructuredWorld;

/// Medios enteros en [−3, 3].
fn half() -> impl Strategy<Value = f64> {
    (-6i32..=6).prop_map(|k| f64::from(k) / 2.0)
}

/// Un número de un material: a veces exactamente 0 (o 1), a veces
/// cualquiera en [0, 1].
fn coefficient() -> impl Strategy<Value = f64> {
    prop_oneof![Just(0.0), Just(1.0), 0.0..1.0f64]
}

fn material() -> impl Strategy<Value = String> {
    let transmit = prop_oneof![
        3 => Just(0.0),
        2 => coefficient(),
        1 => prop_oneof![Just(-0.5), Just(1.25)],
    ];
    material_with(transmit)
}

/// Un material con la transmitancia de `transmit`.
fn material_with(transmit: impl Strategy<Value = f64>) -> impl Strategy<Value = String> {
    let color = [0.0..1.0f64, 0.0..1.0f64, 0.0..1.0f64];
    let shininess = prop_oneof![Just(0.0), Just(1.0), Just(2.0), 0.0..40.0f64];
    (
        color,
        coefficient(),
        coefficient(),
        shininess,
        coefficient(),
        transmit,
        0.5..2.5f64,
    )
        .prop_map(|([r, g, b], kd, ks, n, reflect, transmit, ior)| {
            format!("material {r} {g} {b} {kd} {ks} {n} {reflect} {transmit} {ior}\n")
        })
}

fn object(materials: usize) -> impl Strategy<Value = String> {
    let sphere = (0..materials, [half(), half(), half()], 1..5i32)
        .prop_map(|(m, [x, y, z], r)| format!("sphere {m} {x} {y} {z} {}\n", f64::from(r) / 2.0));
    let axis = prop_oneof![
        Just([0.0, 0.0, 1.0]),
        Just([0.0, 1.0, 0.0]),
        Just([1.0, 0.0, 0.0]),
        Just([0.0, 0.0, -1.0]),
    ];
    let normal = prop_oneof![axis, [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64]];
    let plane = (0..materials, normal, half())
        .prop_map(|(m, [x, y, z], d)| format!("plane {m} {x} {y} {z} {d}\n"));
    prop_oneof![3 => sphere, 1 => plane]
}

fn light() -> impl Strategy<Value = String> {
    let point = (
        [-5.0..5.0f64, -5.0..5.0f64, -5.0..5.0f64],
        [0.0..1.0f64, 0.0..1.0f64],
    )
        .prop_map(|([x, y, z], [a, b])| format!("light point {x} {y} {z} {a} {b} {a}\n"));
    let ambient = (0.0..0.3f64).prop_map(|a| format!("light ambient 0 0 0 {a} {a} {a}\n"));
    prop_oneof![3 => point, 1 => ambient]
}

/// El texto de una escena de la tesis al azar.
fn thesis_scene() -> impl Strategy<Value = String> {
    scene_with(material().boxed(), 1..=3)
}

/// Una escena sin transparencias y con sobremuestreo: la que la escena
/// compilada traza en paquetes, de cuatro muestras en cuatro (con 3×3, el
/// último paquete lleva una sola).
fn opaque_scene() -> impl Strategy<Value = String> {
    scene_with(material_with(Just(0.0)).boxed(), 2..=3)
}

/// El texto de una escena al azar con materiales de `material` y
/// sobremuestreo en `oversampling`.
fn scene_with(
    material: BoxedStrategy<String>,
    oversampling: std::ops::RangeInclusive<u32>,
) -> impl Strategy<Value = String> {
    (1usize..4).prop_flat_map(move |materials| {
        (
            prop::collection::vec(material.clone(), materials),
            prop::collection::vec(object(materials), 0..7),
            prop::collection::vec(light(), 0..4),
            (0u32..=6, oversampling.clone(), 2usize..7, 2usize..6),
            [-6.0..6.0f64, -6.0..6.0f64, -6.0..6.0f64],
            [-1.0..1.0f64, -1.0..1.0f64, -1.0..1.0f64],
            20.0..100.0f64,
        )
            .prop_map(
                |(materials, objects, lights, (depth, n, w, h), eye, look, fov)| {
                    let mut text = format!(
                        "image_size {w} {h}\ndepth {depth}\noversampling {n}\nfield_of_view {fov}\n\
                         camera_position {} {} {}\ncamera_look {} {} {}\ncamera_up 0 0 1\n",
                        eye[0], eye[1], eye[2], look[0], look[1], look[2]
                    );
                    for line in materials.iter().chain(&objects).chain(&lights) {
                        text.push_str(line);
                    }
                    text
                },
            )
    })
}

/// El color de cada píxel con los dos trazadores, canal por canal en bits.
fn compare(scene: &Scene) -> Result<(), TestCaseError> {
    let world = Textured::new(StructuredWorld::auto(MeshWorld::new(scene)), scene);
    let general = Oversampled::over_world(&world, scene);
    let compiled = CompiledScene::compile(scene).expect("una escena de la tesis se compila");
    let bits = |c: practica2_color::Color| [c.r.to_bits(), c.g.to_bits(), c.b.to_bits()];
    for y in 0..scene.camera.height {
        for x in 0..scene.camera.width {
            let (a, b) = (general.render_pixel(x, y), compiled.render_pixel(x, y));
            prop_assert_eq!(
                bits(a),
                bits(b),
                "píxel ({}, {}): {:?} contra {:?}",
                x,
                y,
                a,
                b
            );
        }
    }
    // `trace` también, con un rayo que no sale del ojo y un límite finito.
    let origin = practica1_vector::Vector3::new(0.25, -0.5, 0.75);
    for direction in [scene.camera.look, -scene.camera.look, scene.camera.vhor] {
        for limit in [f64::INFINITY, 2.0] {
            let start = Ray {
                distance: limit,
                ..Ray::new(origin, direction)
            };
            let (mut a, mut b) = (start, start);
            let (ca, cb) = (general.trace(&mut a, 1), compiled.trace(&mut b, 1));
            prop_assert_eq!(
                bits(ca),
                bits(cb),
                "trace desde {:?} hacia {:?}",
                origin,
                direction
            );
            prop_assert_eq!(a.distance.to_bits(), b.distance.to_bits());
            prop_assert_eq!(a.object, b.object);
        }
    }
    Ok(())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 400, ..ProptestConfig::default() })]

    #[test]
    fn la_escena_compilada_da_los_mismos_bits(text in thesis_scene()) {
        let parsed = parse_scene::<Scene>(&text, "azar.txt");
        // Una cámara imposible (mirar en la dirección de `up`) no es escena.
        prop_assume!(parsed.is_ok());
        compare(&parsed.unwrap().scene)?;
    }

    /// Lo mismo en las escenas que van por paquetes.
    #[test]
    fn los_paquetes_dan_los_mismos_bits(text in opaque_scene()) {
        let parsed = parse_scene::<Scene>(&text, "opaca.txt");
        prop_assume!(parsed.is_ok());
        let scene = parsed.unwrap().scene;
        let compiled = CompiledScene::compile(&scene).expect("se compila");
        prop_assert!(compiled.traces_in_packets(), "va por paquetes");
        compare(&scene)?;
    }
}

/// Las escenas del cuaderno también, enteras en tamaño pequeño.
#[test]
fn las_escenas_de_la_tesis_dan_los_mismos_bits() {
    let scenes = [
        include_str!("../../escenas/apendice2-1920x1200.txt"),
        include_str!("../../escenas/proyecto2-figura-3.5.6.txt"),
        include_str!("../../escenas/proyecto2-figura-3.5.2.txt"),
        include_str!("../../escenas/practica7-figura-3.2.3.txt"),
    ];
    for text in scenes {
        let small: String = text
            .lines()
            .map(|l| {
                if l.starts_with("image_size") {
                    "image_size 40 25".to_string()
                } else {
                    l.to_string()
                }
            })
            .collect::<Vec<_>>()
            .join("\n");
        let scene = parse_scene::<Scene>(&small, "tesis.txt").unwrap().scene;
        compare(&scene).unwrap();
    }
}

const BASE: &str = "image_size 8 6\ncamera_position 0 -5 0\ncamera_look 0 0 0\ncamera_up 0 0 1\nmaterial 1 1 1 1 0 1 0 0 1\nsphere 0 0 0 0 1\nlight point 1 2 3 1 1 1\n";

#[test]
fn una_escena_con_malla_o_textura_no_se_compila() {
    let plain = parse_scene::<Scene>(BASE, "base.txt").unwrap().scene;
    assert!(
        CompiledScene::compile(&plain).is_some(),
        "la escena base sí se compila"
    );
    let triangle = format!("{BASE}triangle 0  0 0 0  1 0 0  0 1 0\n");
    let scene = parse_scene::<Scene>(&triangle, "triangulo.txt")
        .unwrap()
        .scene;
    assert!(CompiledScene::compile(&scene).is_none(), "con un triángulo");
    let texture = format!("{BASE}texture 0 checker 1 1 1 0 0 0\n");
    let scene = parse_scene::<Scene>(&texture, "textura.txt").unwrap().scene;
    assert!(CompiledScene::compile(&scene).is_none(), "con una textura");
    let many: String = (0..16).map(|i| format!("sphere 0 {i} 0 0 0.5\n")).collect();
    let scene = parse_scene::<Scene>(&format!("{BASE}{many}"), "muchas.txt")
        .unwrap()
        .scene;
    assert!(
        CompiledScene::compile(&scene).is_none(),
        "con 17 esferas el programa usa la BVH"
    );
}

/// Un empate exacto entre un plano y una esfera (el rayo sube desde abajo
/// hacia el punto donde la esfera toca el plano: los dos a distancia 1): lo
/// gana el que va antes en la escena, en los dos trazadores.
#[test]
fn un_empate_lo_gana_el_primero_de_la_escena() {
    let head = "image_size 4 4\ncamera_position 5 5 5\ncamera_look 0 0 0\ncamera_up 0 0 1\n\
                material 1 0 0 1 0 1 0 0 1\nmaterial 0 1 0 1 0 1 0 0 1\n";
    let plane = "plane 0 0 0 1 0\n";
    let sphere = "sphere 1 0 0 1 1\n";
    for (objects, first) in [
        (format!("{plane}{sphere}"), "el plano"),
        (format!("{sphere}{plane}"), "la esfera"),
    ] {
        let text = format!("{head}{objects}light ambient 0 0 0 1 1 1\n");
        let scene = parse_scene::<Scene>(&text, "empate.txt").unwrap().scene;
        let world = Textured::new(StructuredWorld::auto(MeshWorld::new(&scene)), &scene);
        let general = Oversampled::over_world(&world, &scene);
        let compiled = CompiledScene::compile(&scene).unwrap();
        let up = practica1_vector::Vector3::new(0.0, 0.0, 1.0);
        let start = Ray::new(practica1_vector::Vector3::new(0.0, 0.0, -1.0), up);
        let (mut a, mut b) = (start, start);
        let (ca, cb) = (general.trace(&mut a, 0), compiled.trace(&mut b, 0));
        assert_eq!(
            a.object,
            Some(0),
            "{first} va antes: el trazador general lo elige"
        );
        assert_eq!(
            (b.object, b.distance),
            (a.object, a.distance),
            "{first} va antes"
        );
        assert_eq!(ca, cb);
    }
}
