//! Entradas malas: la construcción termina (sin recursión infinita ni cajas
//! NaN) y el mundo da lo mismo que la fuerza bruta.

use tema4_estructuras::{
    Mesh, MeshWorld, Object, Ray, Sphere, Structure, StructuredWorld, Vector3, World, practica4,
};

fn all_structures() -> [Structure; 2] {
    [Structure::Bvh, Structure::Octree(None)]
}

/// Rayos desde varios puntos hacia el origen y en los ejes.
fn rays() -> Vec<Ray> {
    let mut out = Vec::new();
    for o in [
        Vector3::new(5.0, 4.0, 3.0),
        Vector3::new(0.0, 0.0, 10.0),
        Vector3::new(-7.0, 0.1, 0.0),
        Vector3::new(1e200, 1e200, 0.0),
    ] {
        out.push(Ray::new(o, -o));
        out.push(Ray::new(o, Vector3::new(-1.0, 0.0, 0.0)));
    }
    out
}

fn check(name: &str, base: &practica4::Scene, meshes: &[Mesh]) {
    let brute = MeshWorld {
        base,
        triangles: &[],
        meshes,
    };
    for structure in all_structures() {
        let world = StructuredWorld::new(brute, structure);
        for ray in rays() {
            let (mut a, mut b) = (ray, ray);
            let expected = brute.closest_hit(&mut a);
            let obtained = world.closest_hit(&mut b);
            assert_eq!(
                obtained,
                expected,
                "{name}, {}: el rayo {ray:?} da otro choque que la fuerza bruta",
                structure.name()
            );
        }
    }
}

fn mesh(positions: Vec<Vector3>, triangles: Vec<[u32; 3]>) -> Mesh {
    Mesh::new(0, positions, triangles, vec![], vec![])
}

#[test]
fn mil_triangulos_en_el_mismo_lugar() {
    let p = vec![Vector3::ZERO, Vector3::X, Vector3::Y];
    check(
        "triángulos repetidos",
        &practica4::Scene::default(),
        &[mesh(p, vec![[0, 1, 2]; 1000])],
    );
}

#[test]
fn mil_esferas_con_el_mismo_centro() {
    let mut base = practica4::Scene::default();
    base.objects = (1..=1000)
        .map(|k| Object::Sphere(Sphere::new(0, Vector3::ZERO, f64::from(k) * 1e-3).unwrap()))
        .collect();
    check("esferas concéntricas", &base, &[]);
}

#[test]
fn triangulos_sin_area_y_puntos() {
    let p = vec![
        Vector3::ZERO,
        Vector3::X,
        Vector3::new(2.0, 0.0, 0.0),
        Vector3::Y,
    ];
    let tris = vec![[0, 1, 2], [0, 0, 0], [1, 1, 3], [0, 1, 3], [2, 2, 2]];
    check("sin área", &practica4::Scene::default(), &[mesh(p, tris)]);
}

#[test]
fn coordenadas_enormes_infinitas_y_nan() {
    let big = 1e300;
    let p = vec![
        Vector3::new(-big, -big, 0.0),
        Vector3::new(big, -big, 0.0),
        Vector3::new(0.0, big, 0.0),
        Vector3::new(f64::INFINITY, 0.0, 1.0),
        Vector3::new(f64::NAN, 0.0, 1.0),
        Vector3::new(0.0, 0.0, 1.0),
        Vector3::new(1.0, 0.0, 1.0),
        Vector3::new(0.0, 1.0, 1.0),
    ];
    let tris = vec![
        [0, 1, 2],
        [3, 5, 6],
        [4, 5, 6],
        [4, 4, 4],
        [5, 6, 7],
        [3, 3, 3],
    ];
    let mut base = practica4::Scene::default();
    base.objects = vec![
        Object::Sphere(Sphere::new(0, Vector3::new(big, big, big), big).unwrap()),
        Object::Sphere(Sphere::new(0, Vector3::new(0.5, 0.5, 2.0), 0.25).unwrap()),
    ];
    check("coordenadas extremas", &base, &[mesh(p, tris)]);
}

#[test]
fn una_rejilla_de_cien_mil_triangulos_construye_y_acota_la_memoria() {
    let n = 224u32;
    let mut p = Vec::new();
    for j in 0..=n {
        for i in 0..=n {
            p.push(Vector3::new(f64::from(i), f64::from(j), 0.0));
        }
    }
    let mut tris = Vec::new();
    for j in 0..n {
        for i in 0..n {
            let a = j * (n + 1) + i;
            tris.push([a, a + 1, a + n + 2]);
            tris.push([a, a + n + 2, a + n + 1]);
        }
    }
    let count = tris.len();
    let meshes = [mesh(p, tris)];
    let base = practica4::Scene::default();
    let brute = MeshWorld {
        base: &base,
        triangles: &[],
        meshes: &meshes,
    };
    for structure in all_structures() {
        let world = StructuredWorld::new(brute, structure);
        // Primitivas copiadas (80 B) más árbol: lineal en el número de
        // triángulos (el octree, a lo sumo 8 referencias por primitiva).
        let per = world.memory_bytes() as f64 / count as f64;
        assert!(
            per < 300.0,
            "{}: {per} bytes por triángulo",
            structure.name()
        );
        let ray = Ray::new(Vector3::new(10.3, 20.7, 5.0), Vector3::new(0.1, 0.2, -1.0));
        let (mut a, mut b) = (ray, ray);
        assert_eq!(world.closest_hit(&mut b), brute.closest_hit(&mut a));
    }
}
