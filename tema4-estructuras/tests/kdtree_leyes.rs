//! Leyes del árbol k-d de puntos: el vecino más cercano y la búsqueda de
//! rango dan lo mismo que revisar todos los puntos.

use proptest::prelude::*;
use tema4_estructuras::{KdTree, distance2};

fn points<const K: usize>() -> impl Strategy<Value = Vec<[f64; K]>> {
    // Enteros chicos: muchos empates y puntos repetidos.
    prop::collection::vec(
        prop::array::uniform::<_, K>((-6i32..=6).prop_map(f64::from)),
        0..60,
    )
}

proptest! {
    #[test]
    fn vecino_mas_cercano_como_fuerza_bruta(ps in points::<2>(), q in prop::array::uniform2(-8.0..8.0f64)) {
        let tree = KdTree::new(&ps);
        let obtained = tree.nearest(q).map(|p| distance2(&p, &q));
        let expected = ps.iter().map(|p| distance2(p, &q)).min_by(f64::total_cmp);
        prop_assert_eq!(obtained, expected, "el vecino más cercano no está a la distancia mínima");
        if let Some(p) = tree.nearest(q) {
            prop_assert!(ps.contains(&p), "el vecino {:?} no es uno de los puntos", p);
        }
    }

    #[test]
    fn vecino_mas_cercano_en_3d(ps in points::<3>(), q in prop::array::uniform3(-8.0..8.0f64)) {
        let tree = KdTree::new(&ps);
        let obtained = tree.nearest(q).map(|p| distance2(&p, &q));
        let expected = ps.iter().map(|p| distance2(p, &q)).min_by(f64::total_cmp);
        prop_assert_eq!(obtained, expected);
    }

    #[test]
    fn rango_como_fuerza_bruta(ps in points::<2>(), a in prop::array::uniform2(-7i32..=7), b in prop::array::uniform2(-7i32..=7)) {
        let lo = [f64::from(a[0].min(b[0])), f64::from(a[1].min(b[1]))];
        let hi = [f64::from(a[0].max(b[0])), f64::from(a[1].max(b[1]))];
        let tree = KdTree::new(&ps);
        let mut obtained = tree.range(lo, hi);
        let mut expected: Vec<[f64; 2]> = ps
            .iter()
            .copied()
            .filter(|p| (0..2).all(|k| lo[k] <= p[k] && p[k] <= hi[k]))
            .collect();
        let key = |p: &[f64; 2]| (p[0] as i64, p[1] as i64);
        obtained.sort_by_key(key);
        expected.sort_by_key(key);
        prop_assert_eq!(obtained, expected, "la búsqueda de rango no da los puntos de la caja");
    }

    #[test]
    fn cada_punto_esta_una_vez(ps in points::<2>()) {
        let tree = KdTree::new(&ps);
        prop_assert_eq!(tree.nodes.len(), ps.len());
    }
}
