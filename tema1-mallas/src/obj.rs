//! Lectura de mallas en formato Wavefront OBJ, con el crate `tobj`, y cómo
//! se colocan en la escena.

use std::path::Path;

use tema3_paralelo::{Vector3, describe_io_error};

use crate::Mesh;

/// Cómo se coloca una malla: se escala por `scale`, luego se gira `rotate.x`
/// grados alrededor del eje x, `rotate.y` alrededor del y y `rotate.z`
/// alrededor del z (regla de la mano derecha), y al final se traslada.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Placement {
    /// El factor de escala, positivo.
    pub scale: f64,
    /// Los giros, en grados, en el orden x, y, z.
    pub rotate: Vector3,
    /// La traslación.
    pub translate: Vector3,
}

impl Default for Placement {
    fn default() -> Placement {
        Placement {
            scale: 1.0,
            rotate: Vector3::ZERO,
            translate: Vector3::ZERO,
        }
    }
}

impl Placement {
    /// Gira `v` como dice [`Placement::rotate`] (sin escalar ni trasladar):
    /// para las normales.
    pub fn rotate(&self, v: Vector3) -> Vector3 {
        let (sx, cx) = self.rotate.x.to_radians().sin_cos();
        let (sy, cy) = self.rotate.y.to_radians().sin_cos();
        let (sz, cz) = self.rotate.z.to_radians().sin_cos();
        let v = Vector3::new(v.x, cx * v.y - sx * v.z, sx * v.y + cx * v.z);
        let v = Vector3::new(cy * v.x + sy * v.z, v.y, -sy * v.x + cy * v.z);
        Vector3::new(cz * v.x - sz * v.y, sz * v.x + cz * v.y, v.z)
    }

    /// Coloca el punto `p`.
    pub fn apply(&self, p: Vector3) -> Vector3 {
        self.rotate(p * self.scale) + self.translate
    }
}

/// Un error al leer un OBJ: el mensaje ya dice el archivo y, si se sabe,
/// la línea.
pub type ObjError = String;

/// Lee el OBJ `path` como una malla del material `material`, colocada por
/// `placement`. Con `smooth`, y si el archivo no trae normales (`vn`), las
/// de los vértices se calculan con el «plano promedio».
///
/// Antes de dárselo a `tobj`, una pasada propia revisa lo que `tobj` no
/// localiza: que cada coordenada sea un número finito y que cada índice de
/// una cara exista, con la línea del OBJ en el mensaje.
pub fn load_obj(
    path: &Path,
    material: usize,
    placement: &Placement,
    smooth: bool,
) -> Result<Mesh, ObjError> {
    let name = path.display();
    if path.is_dir() {
        return Err(format!("{name}: es una carpeta, no un archivo OBJ"));
    }
    let bytes = std::fs::read(path).map_err(|e| {
        format!(
            "{name}: no se pudo leer la malla: {}",
            describe_io_error(&e)
        )
    })?;
    let text = String::from_utf8(bytes).map_err(|_| {
        format!("{name}: no es un archivo de texto; una malla se da como OBJ de Wavefront (líneas «v x y z» y «f a b c»)")
    })?;
    check_obj(&text, &name.to_string())?;
    let options = tobj::LoadOptions {
        triangulate: true,
        single_index: true,
        ignore_points: true,
        ignore_lines: true,
    };
    let (models, _) = tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| {
        Err(tobj::LoadError::OpenFileFailed)
    })
    .map_err(|e| format!("{name}: no se pudo leer el OBJ ({e})"))?;
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut texcoords = Vec::new();
    let mut triangles = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let offset = positions.len() as u32;
        positions.extend(m.positions.chunks_exact(3).map(|p| {
            placement.apply(Vector3::new(
                f64::from(p[0]),
                f64::from(p[1]),
                f64::from(p[2]),
            ))
        }));
        normals.extend(m.normals.chunks_exact(3).map(|n| {
            let n = Vector3::new(f64::from(n[0]), f64::from(n[1]), f64::from(n[2]));
            placement.rotate(n).try_normalize().unwrap_or(Vector3::ZERO)
        }));
        // En un OBJ, `v` crece hacia arriba de la imagen; en una textura del
        // cuaderno, la fila 0 es la de arriba (`v = 0`): se invierte.
        texcoords.extend(
            m.texcoords
                .chunks_exact(2)
                .map(|t| [f64::from(t[0]), 1.0 - f64::from(t[1])]),
        );
        triangles.extend(
            m.indices
                .chunks_exact(3)
                .map(|t| [t[0] + offset, t[1] + offset, t[2] + offset]),
        );
    }
    if triangles.is_empty() {
        return Err(format!("{name}: la malla no tiene ningún triángulo"));
    }
    // Las normales y coordenadas de textura sólo valen si las tienen todos.
    if normals.len() != positions.len() {
        normals.clear();
    }
    if texcoords.len() != positions.len() {
        texcoords.clear();
    }
    let mut mesh = Mesh::new(material, positions, triangles, normals, texcoords);
    if smooth && mesh.normals.is_empty() {
        mesh.smooth();
    }
    if !(mesh.bounds.0.is_finite() && mesh.bounds.1.is_finite()) {
        return Err(format!(
            "{name}: colocada en la escena, la malla tiene coordenadas que no son números finitos; revisa scale y translate"
        ));
    }
    Ok(mesh)
}

/// La pasada que localiza los errores: cada `v`, `vt` y `vn` con números
/// finitos, cada índice de una cara `f` dentro de lo ya definido (los
/// negativos cuentan desde el último), al menos un vértice y una cara.
fn check_obj(text: &str, name: &str) -> Result<(), ObjError> {
    let mut counts = [0usize; 3]; // v, vt, vn
    let mut faces = 0;
    for (i, line) in text.lines().enumerate() {
        let at = |what: String| format!("{name}:{}: {what}", i + 1);
        let mut words = line.split_whitespace();
        let keyword = words.next().unwrap_or("");
        let kind = match keyword {
            "v" => Some((0, 3, "el vértice «v»")),
            "vt" => Some((1, 1, "la coordenada de textura «vt»")),
            "vn" => Some((2, 3, "la normal «vn»")),
            _ => None,
        };
        if let Some((k, needed, what)) = kind {
            let values: Vec<&str> = words.collect();
            if values.len() < needed {
                return Err(at(format!("{what} lleva al menos {needed} números")));
            }
            for value in values.iter().take(3) {
                match value.parse::<f64>() {
                    Ok(x) if x.is_finite() => {}
                    _ => {
                        return Err(at(format!(
                            "{what} tiene un valor que no es un número finito: {}",
                            tema3_paralelo::quote(value)
                        )));
                    }
                }
            }
            counts[k] += 1;
        } else if keyword == "f" {
            let refs: Vec<&str> = words.collect();
            if refs.len() < 3 {
                return Err(at("una cara «f» lleva al menos tres vértices".to_string()));
            }
            for r in refs {
                for (k, index) in r.split('/').enumerate().take(3) {
                    if index.is_empty() && k > 0 {
                        continue;
                    }
                    check_index(index, counts[k], k).map_err(&at)?;
                }
            }
            faces += 1;
        }
    }
    if counts[0] == 0 {
        return Err(format!(
            "{name}: no tiene ningún vértice (líneas «v x y z»): ¿es un archivo OBJ?"
        ));
    }
    if faces == 0 {
        return Err(format!(
            "{name}: la malla está vacía: no tiene ninguna cara (líneas «f a b c»)"
        ));
    }
    Ok(())
}

/// Revisa un índice de una cara: `kind` 0 vértice, 1 textura, 2 normal;
/// `count` es cuántos hay definidos hasta esa línea.
fn check_index(text: &str, count: usize, kind: usize) -> Result<(), String> {
    let what = ["el vértice", "la coordenada de textura", "la normal"][kind];
    let Ok(index) = text.parse::<i64>() else {
        return Err(format!(
            "el índice de {} {} no es un número entero",
            &what[3..],
            tema3_paralelo::quote(text)
        ));
    };
    let count = count as i64;
    let resolved = if index < 0 { count + index + 1 } else { index };
    if index == 0 || resolved < 1 || resolved > count {
        return Err(format!(
            "la cara usa {what} {index}, que no existe: hasta esta línea hay {count} (los índices van de 1 a {count}, o de −1 hacia atrás)"
        ));
    }
    Ok(())
}
