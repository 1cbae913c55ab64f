//! Tabla 4.4.1: el ejemplo de árbol k-d de la tesis (§4.4, L3474–L3476).
//!
//! Entrada: (2,3), (5,4), (9,6), (4,7), (8,1), (7,2); el eje alterna x, y
//! por nivel y cada nodo es la mediana (índice n/2) de sus puntos ordenados
//! por ese eje. La tesis anuncia «Salida: un árbol bidimensional k-d» y no lo
//! muestra (fe de erratas C4-9); las filas son el árbol que sale. Una prueba
//! por fila.

use apoyo::test;
use tema4_estructuras::KdTree;

const ENTRADA: [[f64; 2]; 6] = [[2., 3.], [5., 4.], [9., 6.], [4.0, 7.], [8., 1.], [7., 2.]];

/// El nodo al que se llega desde la raíz por el camino `path` (`L`, `R`).
fn node(tree: &KdTree<2>, path: &str) -> Option<([f64; 2], usize)> {
    let mut at = 0;
    for step in path.chars() {
        let n = &tree.nodes[at];
        at = if step == 'L' { n.left? } else { n.right? };
    }
    tree.nodes.get(at).map(|n| (n.point, n.axis))
}

/// Una fila: el nodo del camino `path` es `expected` y parte por `axis`.
fn row(fila: usize, path: &str, expected: Option<([f64; 2], usize)>) {
    let tree = KdTree::new(&ENTRADA);
    let obtained = node(&tree, path);
    assert_eq!(
        obtained, expected,
        "tabla 4.4.1, fila {fila} (nodo «{path}»): se esperaba {expected:?} (punto, eje), se obtuvo {obtained:?}"
    );
}

#[test]
fn fila_1_la_raiz_es_7_2_y_parte_por_x() {
    row(1, "", Some(([7., 2.], 0)));
}

#[test]
fn fila_2_izquierdo_5_4_parte_por_y() {
    row(2, "L", Some(([5., 4.], 1)));
}

#[test]
fn fila_3_derecho_9_6_parte_por_y() {
    row(3, "R", Some(([9., 6.], 1)));
}

#[test]
fn fila_4_izquierdo_de_5_4_es_2_3() {
    row(4, "LL", Some(([2., 3.], 0)));
}

#[test]
fn fila_5_derecho_de_5_4_es_4_7() {
    row(5, "LR", Some(([4., 7.], 0)));
}

#[test]
fn fila_6_izquierdo_de_9_6_es_8_1() {
    row(6, "RL", Some(([8., 1.], 0)));
}

#[test]
fn fila_7_9_6_no_tiene_derecho() {
    row(7, "RR", None);
}

#[test]
fn fila_8_el_arbol_impreso() {
    let expected = "\
(7,2) [x]
 ├─L (5,4) [y]
 │   ├─L (2,3) [x]
 │   └─R (4,7) [x]
 └─R (9,6) [y]
     └─L (8,1) [x]
";
    let obtained = KdTree::new(&ENTRADA).render();
    assert_eq!(
        obtained, expected,
        "tabla 4.4.1, fila 8 (el árbol impreso): se esperaba\n{expected}se obtuvo\n{obtained}"
    );
}
