//! Tabla 3.1.1 de la tesis, la prueba de la Práctica VI.
//!
//! La tesis sólo pide «un archivo de escena → una imagen con luces y
//! sombras» (fe de erratas VI-8). Aquí va la tabla de sombras de la fe de
//! erratas §7: un punto del plano z = 0 cerca del origen, una luz puntual en
//! (0, 0, 10) y esferas de radio 0.5 sobre el eje z, translúcidas
//! (`transmit 0.5`) en z = 3, 6 y 20 (ésta detrás de la luz) y una opaca en
//! z = 2. Cada fila cambia el orden de los objetos en el archivo.
//!
//! El valor correcto es el producto de la transmitancia de los objetos que
//! están *entre* el punto y la luz, sea cual sea el orden. Cada prueba anota
//! el valor que da el programa de la tesis (ANEXO), que cuenta objetos detrás
//! de la luz (VI-1) y depende del orden del archivo (VI-2).

use practica6_luces::{
    Light, LightType, Ray, Scene, SceneError, Vector3, Warning, World, calculate_shadow,
    offset_point, parse_scene,
};

/// Los objetos de la tabla, como líneas del archivo de escena.
/// Material 0: opaco; 1: translúcido (transmit 0.5); 2: el plano, opaco.
fn object_line(name: &str) -> &'static str {
    match name {
        "trans3" => "sphere 1 0 0 3 0.5",
        "trans6" => "sphere 1 0 0 6 0.5",
        "trans20" => "sphere 1 0 0 20 0.5",
        "opaque2" => "sphere 0 0 0 2 0.5",
        "plane" => "plane 2 0 0 1 0",
        // Una esfera perfectamente transparente, para la prueba de transmit 1.
        "clear3" => "sphere 3 0 0 3 0.5",
        "opaque20" => "sphere 0 0 0 20 0.5",
        _ => panic!("objeto desconocido {name}"),
    }
}

/// El texto de la escena con los objetos en el orden dado.
fn scene_text(objects: &[&str]) -> String {
    let mut text = String::from(
        "image_size 32 32\n\
         camera_position 4 3 1\n\
         camera_look 0 0 0\n\
         # r g b diffuse specular shininess reflect transmit ior\n\
         material 0.9 0.9 0.9 1 0 0 0 0 1\n\
         material 0.2 0.8 0.2 1 0 0 0 0.5 1\n\
         material 0.2 0.2 0.9 1 0 0 0 0 1\n\
         material 1 1 1 1 0 0 0 1 1\n\
         light ambient 0 0 0 0.1 0.1 0.1\n\
         light point 0 0 10 1 1 1\n",
    );
    for name in objects {
        text.push_str(object_line(name));
        text.push('\n');
    }
    text
}

fn load(objects: &[&str]) -> Scene {
    parse_scene::<Scene>(&scene_text(objects), "tabla-3.1.1.txt")
        .unwrap_or_else(|e| panic!("la escena debe cargar: {e}"))
        .scene
}

/// La sombra en un punto del plano z = 0 cerca del origen, visto por un
/// rayo que baja hacia él: el punto sale de una intersección de verdad y se
/// separa de la superficie con `offset_point`, como hace el trazador.
fn shadow_on_plane(objects: &[&str]) -> f64 {
    let scene = load(objects);
    let plane = objects.iter().position(|o| *o == "plane").unwrap();
    let mut ray = Ray::new(
        Vector3::new(0.03, 0.02, 1.0),
        Vector3::new(-0.02, -0.01, -1.0),
    );
    let hit = scene
        .closest_hit(&mut ray)
        .expect("el rayo debe tocar el plano");
    assert_eq!(hit.object, plane, "el rayo debe tocar el plano: {hit:?}");
    assert!(hit.point.z.abs() < 1e-12 && hit.point.x.abs() < 0.02 && hit.point.y.abs() < 0.02);
    let origin = offset_point(&hit, -ray.direction);
    assert!(
        origin.z > 0.0,
        "el origen debe quedar sobre el plano: {origin:?}"
    );
    let light = scene
        .lights
        .iter()
        .find(|l| l.kind == LightType::Point)
        .unwrap();
    assert_eq!(light.position, Vector3::new(0.0, 0.0, 10.0));
    calculate_shadow(scene.world(), origin, light.position)
}

// --- Las filas de la tabla (fe de erratas §7, columna «correcto»). ---

#[test]
fn fila_1_trans3_trans6_trans20_plano() {
    // Tesis (ANEXO): 0.5. Correcto: 0.5 · 0.5 = 0.25 (la esfera en z = 20
    // está detrás de la luz y no cuenta).
    assert_eq!(
        shadow_on_plane(&["trans3", "trans6", "trans20", "plane"]),
        0.25
    );
}

#[test]
fn fila_2_trans6_trans3_trans20_plano() {
    // Tesis: 0.25 (coincide por casualidad del orden).
    assert_eq!(
        shadow_on_plane(&["trans6", "trans3", "trans20", "plane"]),
        0.25
    );
}

#[test]
fn fila_3_trans20_trans6_trans3_plano() {
    // Tesis: 0.125: cuenta la esfera detrás de la luz (fe de erratas VI-1).
    assert_eq!(
        shadow_on_plane(&["trans20", "trans6", "trans3", "plane"]),
        0.25
    );
}

#[test]
fn fila_4_trans3_plano_trans6() {
    // Tesis: 0.5: tras el plano, que se «choca» a sí mismo en t = 0, la
    // esfera en z = 6 ya no se prueba (fe de erratas VI-2).
    assert_eq!(shadow_on_plane(&["trans3", "plane", "trans6"]), 0.25);
}

#[test]
fn fila_5_opaca2_plano() {
    // Tesis: 0.0 (correcto).
    assert_eq!(shadow_on_plane(&["opaque2", "plane"]), 0.0);
}

#[test]
fn fila_6_plano_opaca2() {
    // Tesis: 1.0, ¡sin sombra! El plano primero anula todas sus sombras (VI-2).
    assert_eq!(shadow_on_plane(&["plane", "opaque2"]), 0.0);
}

#[test]
fn fila_7_plano_trans3_trans6() {
    // Tesis: 1.0, por la misma razón (VI-2).
    assert_eq!(shadow_on_plane(&["plane", "trans3", "trans6"]), 0.25);
}

// --- Más casos de la misma escena. ---

#[test]
fn sin_obstaculos_llega_toda_la_luz() {
    assert_eq!(shadow_on_plane(&["plane"]), 1.0);
}

#[test]
fn un_objeto_detras_de_la_luz_no_da_sombra() {
    // Tesis: 0.0 con la esfera opaca en z = 20 (el rayo de sombra no se
    // detiene en la luz, VI-1).
    assert_eq!(shadow_on_plane(&["opaque20", "plane"]), 1.0);
    assert_eq!(shadow_on_plane(&["plane", "trans20"]), 1.0);
}

#[test]
fn transmit_1_no_da_sombra() {
    // transmit es la transmitancia: 1 es perfectamente transparente (VI-3).
    assert_eq!(shadow_on_plane(&["clear3", "plane"]), 1.0);
    assert_eq!(shadow_on_plane(&["plane", "clear3", "trans6"]), 0.5);
}

#[test]
fn una_esfera_opaca_gana_a_las_translucidas() {
    assert_eq!(
        shadow_on_plane(&["trans3", "opaque2", "trans6", "plane"]),
        0.0
    );
}

#[test]
fn el_rayo_de_sombra_se_detiene_en_la_luz() {
    // La luz justo antes de la esfera en z = 6: sólo cuenta la de z = 3.
    let scene = load(&["trans3", "trans6", "plane"]);
    let origin = Vector3::new(0.0, 0.0, 1e-9);
    let just_below = Vector3::new(0.0, 0.0, 5.4);
    let just_above = Vector3::new(0.0, 0.0, 5.6);
    assert_eq!(calculate_shadow(scene.world(), origin, just_below), 0.5);
    assert_eq!(calculate_shadow(scene.world(), origin, just_above), 0.25);
}

// --- La palabra clave `light`. ---

const CAMERA: &str = "camera_position 5 5 5\ncamera_look 0 0 0\n";

fn parse(extra: &str) -> Result<(Scene, Vec<Warning>), SceneError> {
    let text = format!("{CAMERA}{extra}");
    parse_scene::<Scene>(&text, "luz.txt").map(|l| (l.scene, l.warnings))
}

fn warnings_text(warnings: &[Warning]) -> String {
    warnings
        .iter()
        .map(ToString::to_string)
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn luz_puntual() {
    let (scene, warnings) = parse("light point 1 -2 3.5 0.5 0.25 1\n").unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(
        scene.lights,
        vec![Light {
            kind: LightType::Point,
            position: Vector3::new(1.0, -2.0, 3.5),
            color: practica6_luces::Color::new(0.5, 0.25, 1.0),
        }]
    );
}

#[test]
fn luz_ambiental_y_orden_del_archivo() {
    let (scene, warnings) =
        parse("light ambient 0 0 0 0.1 0.2 0.3\nlight point 0 0 9 1 1 1\n").unwrap();
    assert!(warnings.is_empty(), "{warnings:?}");
    assert_eq!(scene.lights.len(), 2);
    assert_eq!(scene.lights[0].kind, LightType::Ambient);
    assert_eq!(
        scene.lights[0].color,
        practica6_luces::Color::new(0.1, 0.2, 0.3)
    );
    assert_eq!(scene.lights[1].kind, LightType::Point);
    assert_eq!(scene.lights[1].position, Vector3::new(0.0, 0.0, 9.0));
}

#[test]
fn la_escena_de_la_practica_iv_sigue_intacta() {
    let (scene, _) = parse(
        "material 1 0 0 1 0 0 0 0 1\nsphere 0 0 0 1 1\nlight point 0 0 9 1 1 1\nplane 0 0 0 1 0\n",
    )
    .unwrap();
    assert_eq!(scene.objects.len(), 2);
    assert_eq!(scene.materials.len(), 1);
    assert_eq!(scene.cam_pos, Vector3::new(5.0, 5.0, 5.0));
}

#[test]
fn luz_con_el_tipo_al_final_como_en_la_practica_vii() {
    // La escena de la Figura 3.2.3 escribe el tipo al final (fe de erratas
    // VII-1); la tesis lee entonces el tipo «-2.0» e ignora la luz. Aquí se
    // acepta con un aviso que da la forma canónica.
    let (scene, warnings) =
        parse("light -2.0 1.0 4.0 1.0 1.0 1.0 point\nlight 0.0 0.0 4.0 0.1 0.1 0.1 ambient\n")
            .unwrap();
    assert_eq!(
        scene.lights[0],
        Light {
            kind: LightType::Point,
            position: Vector3::new(-2.0, 1.0, 4.0),
            color: practica6_luces::Color::WHITE,
        }
    );
    assert_eq!(scene.lights[1].kind, LightType::Ambient);
    assert_eq!(scene.lights[1].color, practica6_luces::Color::gray(0.1));
    insta::assert_snapshot!(warnings_text(&warnings));
}

#[test]
fn tipo_de_luz_desconocido_es_un_error() {
    // La tesis ignora en silencio una luz de otro tipo (fe de erratas VI-6).
    let e = parse("light sun 0 0 10 1 1 1\n").unwrap_err();
    assert_eq!((e.location.line, e.location.column), (3, 7));
    let e2 = parse("light 0 0 10 1 1 1 sun\n").unwrap_err();
    assert_eq!((e2.location.line, e2.location.column), (3, 20));
    insta::assert_snapshot!(format!("{e}\n{e2}"));
}

#[test]
fn numero_equivocado_de_valores_es_un_error() {
    for text in [
        "light point 0 0 10 1 1\n",
        "light point 0 0 10 1 1 1 1\n",
        "light 0 0 10 1 1 1\n",
        "light\n",
    ] {
        let e = parse(text).unwrap_err();
        assert_eq!(e.location.line, 3, "{text}: {e}");
        assert!(
            e.message.contains('7') && e.message.contains("light"),
            "{text}: {e}"
        );
    }
}

#[test]
fn un_valor_que_no_es_numero_es_un_error() {
    let e = parse("light point 0 0 diez 1 1 1\n").unwrap_err();
    assert_eq!((e.location.line, e.location.column), (3, 17));
    assert!(e.message.contains("diez"), "{e}");
}

#[test]
fn color_de_luz_negativo_es_un_error() {
    for (text, column) in [
        ("light point 0 0 10 -1 1 1\n", 20),
        ("light ambient 0 0 0 0.1 -0.1 0.1\n", 21),
    ] {
        let e = parse(text).unwrap_err();
        assert_eq!((e.location.line, e.location.column), (3, column), "{e}");
        assert!(e.message.contains("negativ"), "{e}");
    }
    // Cero sí vale: una luz apagada.
    assert!(parse("light point 0 0 10 0 0 0\n").is_ok());
}

#[test]
fn la_palabra_light_se_sugiere_y_se_conoce() {
    let mut known = Vec::new();
    <Scene as practica6_luces::SceneKeywords>::keywords(&mut known);
    assert!(known.contains(&"light") && known.contains(&"sphere"));
    let e = parse("ligth point 0 0 10 1 1 1\n").unwrap_err();
    assert!(e.message.contains("«light»"), "{e}");
}
