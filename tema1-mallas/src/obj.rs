//! Lectura de mallas en formato Wavefront OBJ, con el crate `tobj`, y cómo
//! se colocan en la escena.

use std::path::Path;

use practica1_vector::Vector3;
use practica4_escena::quote;
use tema3_paralelo::{
    BYTES_PER_TRIANGLE, BYTES_PER_VERTEX,
    files::{check_regular, read_limited, shown_path},
    reserve,
};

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

/// Lo más que se lee de un OBJ: 2 GiB (el dragón completo de Stanford
/// mide unos 60 MB). Antes de llegar a ese tope, manda `--memoria`.
pub const MAX_OBJ_BYTES: u64 = 2 << 30;

/// Lo más que puede medir, en valor absoluto, una coordenada de textura
/// `vt`: más allá, `u · escala · ancho` de una imagen deja de caber en los
/// enteros con que se cuentan los texels, y el color sale sin sentido.
pub const MAX_TEXCOORD: f64 = 1e6;

/// Una malla leída y, si se omitieron caras sin área, el aviso que lo dice
/// (uno por archivo, con la cuenta).
#[derive(Debug, Clone)]
pub struct LoadedMesh {
    /// La malla, sin caras sin área.
    pub mesh: Mesh,
    /// El aviso, si se omitió alguna cara.
    pub warning: Option<String>,
}

/// Lee el OBJ `path` como una malla del material `material`, colocada por
/// `placement`. Con `smooth`, y si el archivo no trae normales (`vn`), las
/// de los vértices se calculan con el «plano promedio». Como
/// [`read_obj`], sin el aviso de las caras omitidas.
pub fn load_obj(
    path: &Path,
    material: usize,
    placement: &Placement,
    smooth: bool,
) -> Result<Mesh, ObjError> {
    read_obj(path, material, placement, smooth).map(|loaded| loaded.mesh)
}

/// Lee el OBJ `path` como [`load_obj`], y dice en un aviso cuántas caras
/// sin área (vértices repetidos o los tres en línea) se omitieron: no se
/// ven, y su normal no existe.
///
/// El archivo se lee sólo si es un archivo normal (una FIFO o un
/// dispositivo se rechazan sin abrirlos) y cabe en el presupuesto de
/// memoria (ver [`tema3_paralelo::reserve`]): primero por su tamaño, luego
/// por los vértices y triángulos contados. Antes de dárselo a `tobj`, una
/// pasada propia revisa lo que `tobj` no localiza: que cada coordenada sea
/// un número finito y que cada índice de una cara exista, con la línea del
/// OBJ en el mensaje. Las coordenadas se leen en `f64`, como las líneas
/// `triangle` de la escena.
pub fn read_obj(
    path: &Path,
    material: usize,
    placement: &Placement,
    smooth: bool,
) -> Result<LoadedMesh, ObjError> {
    use rayon::prelude::*;
    let name = shown_path(path);
    let size = check_regular(path, "la malla")?;
    reserve(size, &format!("el texto de la malla {name} ({size} bytes)"))?;
    let bytes = read_limited(path, "la malla", MAX_OBJ_BYTES)?;
    let text = String::from_utf8(bytes).map_err(|_| {
        format!("{name}: no es un archivo de texto; una malla se da como OBJ de Wavefront (líneas «v x y z» y «f a b c»)")
    })?;
    // Una marca BOM de UTF-8 al principio no es parte de la primera línea.
    let text = text.strip_prefix('\u{feff}').unwrap_or(&text);
    let reserve_counts = |counts: &Counts| {
        let vertices = counts.vertices.min(3 * counts.triangles);
        let bytes = vertices
            .saturating_mul(BYTES_PER_VERTEX)
            .saturating_add(counts.triangles.saturating_mul(BYTES_PER_TRIANGLE));
        reserve(
            bytes,
            &format!(
                "la malla {name} ({} triángulos, {} vértices)",
                counts.triangles, counts.vertices
            ),
        )
    };
    // Un OBJ de sólo vértices y triángulos (los de los escáneres) se lee en
    // paralelo y da lo mismo que `tobj`; cualquier otro, o uno con un error,
    // va por la pasada que localiza los errores y por `tobj`.
    let models = match read_plain(text, PLAIN_CHUNK_BYTES) {
        Some((counts, model)) => {
            reserve_counts(&counts)?;
            vec![model]
        }
        None => {
            let counts = check_obj(text, &name)?;
            reserve_counts(&counts)?;
            let options = tobj::LoadOptions {
                triangulate: true,
                single_index: true,
                ignore_points: true,
                ignore_lines: true,
            };
            let (models, _) = tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| {
                Err(tobj::LoadError::OpenFileFailed)
            })
            .map_err(|e| {
                format!(
                    "{name}: no se pudo leer el OBJ: {}",
                    describe_tobj_error(&e)
                )
            })?;
            models
        }
    };
    let mut positions = Vec::new();
    let mut normals = Vec::new();
    let mut texcoords = Vec::new();
    let mut triangles = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let offset = positions.len() as u32;
        positions.par_extend(
            m.positions
                .par_chunks_exact(3)
                .with_min_len(1 << 12)
                .map(|p| placement.apply(Vector3::new(p[0], p[1], p[2]))),
        );
        normals.extend(m.normals.chunks_exact(3).map(|n| {
            let n = Vector3::new(n[0], n[1], n[2]);
            placement.rotate(n).try_normalize().unwrap_or(Vector3::ZERO)
        }));
        // En un OBJ, `v` crece hacia arriba de la imagen; en una textura del
        // cuaderno, la fila 0 es la de arriba (`v = 0`): se invierte.
        texcoords.extend(m.texcoords.chunks_exact(2).map(|t| [t[0], 1.0 - t[1]]));
        triangles.extend(
            m.indices
                .chunks_exact(3)
                .map(|t| [t[0] + offset, t[1] + offset, t[2] + offset]),
        );
    }
    if triangles.is_empty() {
        return Err(format!("{name}: la malla no tiene ningún triángulo"));
    }
    // Las caras sin área no se ven: se omiten, con un solo aviso.
    let total = triangles.len();
    // (En los hilos de rayon: el mismo orden que `retain`.)
    let triangles: Vec<[u32; 3]> = triangles
        .into_par_iter()
        .with_min_len(1 << 12)
        .filter(|t| has_area(t.map(|i| positions[i as usize])))
        .collect();
    let dropped = total - triangles.len();
    if triangles.is_empty() {
        return Err(format!(
            "{name}: ninguna de sus {total} caras tiene área (en cada una hay vértices repetidos o los tres están en línea): la malla no se vería"
        ));
    }
    let warning = (dropped > 0).then(|| {
        format!(
            "{name}: se omiten {dropped} de sus {total} triángulos, que no tienen área (vértices repetidos o los tres en línea) y no se verían"
        )
    });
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
        let placed = *placement != Placement::default();
        return Err(if placed {
            format!(
                "{name}: colocada en la escena, la malla tiene coordenadas que no son números finitos; revisa scale y translate"
            )
        } else {
            format!("{name}: la malla tiene coordenadas que no son números finitos")
        });
    }
    Ok(LoadedMesh { mesh, warning })
}

/// Si el triángulo `[a, b, c]` tiene área: su producto cruz no es cero
/// frente al tamaño de sus lados (con vértices distintos en línea, el
/// seno del ángulo entre los lados es cero, o casi: menos de 1e-12).
fn has_area([a, b, c]: [Vector3; 3]) -> bool {
    let (e1, e2) = (b - a, c - a);
    let area = e1.cross(e2).module();
    area > 1e-12 * e1.module() * e2.module() && area > 0.0
}

/// Un error de `tobj`, en español. La pasada propia ([`check_obj`]) ya
/// localiza casi todos con su línea; los que quedan son de `tobj`.
fn describe_tobj_error(e: &tobj::LoadError) -> &'static str {
    use tobj::LoadError as E;

    match e {
        E::PositionParseError => "un vértice «v» no se pudo leer",
        E::ColorParseError => {
            "un vértice «v» lleva color, pero no los tres números R G B (o lleva de más)"
        }
        E::NormalParseError => "una normal «vn» no se pudo leer",
        E::TexcoordParseError => "una coordenada de textura «vt» no se pudo leer",
        E::FaceParseError | E::InvalidPolygon => "una cara «f» no se pudo leer",
        E::FaceVertexOutOfBounds => "una cara «f» usa un vértice que no existe",
        E::FaceTexCoordOutOfBounds => "una cara «f» usa una coordenada de textura que no existe",
        E::FaceNormalOutOfBounds => "una cara «f» usa una normal que no existe",
        E::FaceColorOutOfBounds => {
            "una cara «f» usa un vértice sin color, y otros vértices sí lo llevan: o todos los «v» llevan color R G B, o ninguno"
        }
        E::ScalingByZeroError => "un vértice «v» lleva un cuarto valor w igual a cero",
        E::MaterialParseError => "una línea de materiales («mtllib» o «usemtl») no se pudo leer",
        E::InvalidObjectName => "el nombre de un objeto («o» o «g») no es válido",
        E::UnrecognizedCharacter => "hay un carácter que no se reconoce",
        _ => "el archivo no es un OBJ que se pueda leer",
    }
}

/// Cuántos bytes del OBJ lee cada tarea de [`read_plain`].
const PLAIN_CHUNK_BYTES: usize = 1 << 20;

/// Lo que lee una tarea de [`read_plain`] de su pedazo de líneas.
#[derive(Default)]
struct PlainChunk {
    /// Las posiciones de sus líneas `v`.
    positions: Vec<f64>,
    /// Los índices de sus caras, desde 0 (el número de la línea `v`).
    faces: Vec<[u32; 3]>,
    /// Lo más que una cara de este pedazo se adelanta a las `v` del mismo
    /// pedazo leídas hasta su línea (índice − `v` leídas): debe caber en
    /// las `v` de los pedazos anteriores.
    ahead: u64,
}

/// La lectura rápida de un OBJ de la forma más común en las mallas
/// grandes: líneas `v x y z` (tres números finitos), `f a b c` (tres
/// índices positivos a vértices ya definidos, sin `/`), comentarios `#` y
/// líneas vacías. Los pedazos de unos [`PLAIN_CHUNK_BYTES`] se leen en
/// hilos de rayon, y los vértices quedan en el orden en que los usan las
/// caras por primera vez: el mismo [`tobj::Model`] que da `tobj` con
/// `single_index`. `None` si hay cualquier otra cosa (o un error): entonces
/// se lee como siempre, con los mensajes de [`check_obj`].
fn read_plain(text: &str, chunk_bytes: usize) -> Option<(Counts, tobj::Model)> {
    use rayon::prelude::*;
    // Los pedazos terminan justo después de un fin de línea.
    let bytes = text.as_bytes();
    let mut pieces = Vec::new();
    let mut start = 0;
    while start < bytes.len() {
        let mut end = (start + chunk_bytes.max(1)).min(bytes.len());
        while end < bytes.len() && bytes[end - 1] != b'\n' {
            end += 1;
        }
        pieces.push(&text[start..end]);
        start = end;
    }
    let chunks: Vec<PlainChunk> = pieces
        .par_iter()
        .map(|piece| plain_chunk(piece))
        .collect::<Option<_>>()?;
    let mut defined = 0u64;
    for chunk in &chunks {
        if chunk.ahead > defined {
            return None;
        }
        defined += (chunk.positions.len() / 3) as u64;
    }
    let faces: usize = chunks.iter().map(|c| c.faces.len()).sum();
    if defined == 0 || faces == 0 || defined > u64::from(u32::MAX) {
        return None;
    }
    let positions: Vec<f64> = chunks
        .iter()
        .flat_map(|c| c.positions.iter().copied())
        .collect();
    // Cada vértice, numerado la primera vez que lo usa una cara.
    let mut number = vec![u32::MAX; defined as usize];
    let mut mesh = tobj::Mesh {
        indices: Vec::with_capacity(3 * faces),
        ..tobj::Mesh::default()
    };
    for face in chunks.iter().flat_map(|c| &c.faces) {
        for &v in face {
            let n = &mut number[v as usize];
            if *n == u32::MAX {
                *n = (mesh.positions.len() / 3) as u32;
                mesh.positions
                    .extend_from_slice(&positions[3 * v as usize..3 * v as usize + 3]);
            }
            mesh.indices.push(*n);
        }
    }
    let counts = Counts {
        vertices: defined,
        triangles: faces as u64,
    };
    Some((counts, tobj::Model::new(mesh, "unnamed_object".to_string())))
}

/// Un pedazo de líneas de [`read_plain`], o `None` si tiene algo que la
/// lectura rápida no lee.
fn plain_chunk(piece: &str) -> Option<PlainChunk> {
    let mut chunk = PlainChunk::default();
    for line in piece.lines() {
        let mut words = line.split_whitespace();
        match words.next() {
            None | Some("#") => {}
            Some("v") => {
                for _ in 0..3 {
                    let x: f64 = words.next()?.parse().ok()?;
                    if !x.is_finite() {
                        return None;
                    }
                    chunk.positions.push(x);
                }
                if words.next().is_some() {
                    return None;
                }
            }
            Some("f") => {
                let mut face = [0u32; 3];
                let read = (chunk.positions.len() / 3) as u64;
                for v in &mut face {
                    let index: u64 = words.next()?.parse().ok()?;
                    if index == 0 || index > u64::from(u32::MAX) {
                        return None;
                    }
                    chunk.ahead = chunk.ahead.max(index.saturating_sub(read));
                    *v = (index - 1) as u32;
                }
                if words.next().is_some() {
                    return None;
                }
                chunk.faces.push(face);
            }
            Some(_) => return None,
        }
    }
    Some(chunk)
}

/// Lo que cuenta la pasada que localiza los errores.
struct Counts {
    /// Líneas `v`.
    vertices: u64,
    /// Triángulos que salen de las caras (una de `k` vértices da `k − 2`).
    triangles: u64,
}

/// La pasada que localiza los errores: cada `v`, `vt` y `vn` con números
/// finitos, cada índice de una cara `f` dentro de lo ya definido (los
/// negativos cuentan desde el último), al menos un vértice y una cara. Las
/// `vt` miden a lo más [`MAX_TEXCOORD`]; un vértice lleva 3 números, o 6
/// si lleva color (`tobj` no acepta otra cosa).
fn check_obj(text: &str, name: &str) -> Result<Counts, ObjError> {
    let mut counts = [0usize; 3]; // v, vt, vn
    let mut faces = 0;
    let mut triangles = 0u64;
    let mut coloured: Option<(bool, usize)> = None;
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
                    Ok(x) if k == 1 && x.abs() > MAX_TEXCOORD => {
                        return Err(at(format!(
                            "{what} tiene un valor de más de {MAX_TEXCOORD:e} en valor absoluto: {}; las coordenadas de textura suelen ir de 0 a 1",
                            quote(value)
                        )));
                    }
                    Ok(x) if x.is_finite() => {}
                    _ => {
                        return Err(at(format!(
                            "{what} tiene un valor que no es un número finito: {}",
                            quote(value)
                        )));
                    }
                }
            }
            if k == 0 {
                let has_colour = values.len() >= 6;
                match coloured {
                    None => coloured = Some((has_colour, i + 1)),
                    Some((c, first)) if c != has_colour => {
                        return Err(at(format!(
                            "este vértice {} color y el de la línea {first} {}: o todos los «v» llevan color R G B, o ninguno",
                            if has_colour { "lleva" } else { "no lleva" },
                            if c { "sí" } else { "no" }
                        )));
                    }
                    Some(_) => {}
                }
            }
            counts[k] += 1;
        } else if keyword == "f" {
            let refs: Vec<&str> = words.collect();
            if refs.len() < 3 {
                return Err(at("una cara «f» lleva al menos tres vértices".to_string()));
            }
            triangles += refs.len() as u64 - 2;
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
    Ok(Counts {
        vertices: counts[0] as u64,
        triangles,
    })
}

/// Revisa un índice de una cara: `kind` 0 vértice, 1 textura, 2 normal;
/// `count` es cuántos hay definidos hasta esa línea.
fn check_index(text: &str, count: usize, kind: usize) -> Result<(), String> {
    let what = ["el vértice", "la coordenada de textura", "la normal"][kind];
    let Ok(index) = text.parse::<i64>() else {
        return Err(format!(
            "el índice de {} {} no es un número entero",
            &what[3..],
            quote(text)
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

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// Lo que da `tobj` con las opciones de [`read_obj`], si lo lee.
    fn with_tobj(text: &str) -> Option<Vec<tobj::Model>> {
        let options = tobj::LoadOptions {
            triangulate: true,
            single_index: true,
            ignore_points: true,
            ignore_lines: true,
        };
        tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| {
            Err(tobj::LoadError::OpenFileFailed)
        })
        .ok()
        .map(|(models, _)| models)
    }

    /// Una línea de un OBJ: casi siempre un vértice o un triángulo que usa
    /// vértices ya definidos, a veces algo que la lectura rápida no lee
    /// (índices que no existen, negativos, con `/`, normales, cuadros).
    fn line() -> impl Strategy<Value = (u8, f64, f64, f64, u32, u32, u32)> {
        (
            0u8..40,
            -1e3..1e3f64,
            -1.0..1.0f64,
            -1e-3..1e-3f64,
            0u32..60,
            0u32..60,
            0u32..60,
        )
    }

    fn text_of(lines: &[(u8, f64, f64, f64, u32, u32, u32)], odd: bool) -> (String, bool) {
        let (mut text, mut defined, mut plain) = (String::new(), 0u32, true);
        for &(kind, x, y, z, a, b, c) in lines {
            let idx = |i: u32| if defined == 0 { 1 } else { 1 + i % defined };
            match kind {
                0..=15 => {
                    text.push_str(&format!("v {x} {y} {z}\n"));
                    defined += 1;
                }
                16..=31 => {
                    let (a, b, c) = (idx(a), idx(b), idx(c));
                    text.push_str(&format!("f {a} {b}  {c}\r\n"));
                    plain &= defined > 0;
                }
                32 => text.push_str("# un comentario\n\n"),
                33 if odd => {
                    text.push_str(&format!("f {} 1 1\n", defined + 1 + a % 3));
                    plain = false;
                }
                34 if odd => {
                    text.push_str("f -1 -1 -1\n");
                    plain = false;
                }
                35 if odd => {
                    text.push_str("vn 0 0 1\nf 1//1 1//1 1//1\n");
                    plain = false;
                }
                36 if odd => {
                    text.push_str(&format!("f {} {} {} {}\n", idx(a), idx(b), idx(c), idx(a)));
                    plain = false;
                }
                37 if odd => {
                    text.push_str("v 1 2 3 0.5\n");
                    defined += 1;
                    plain = false;
                }
                _ => {}
            }
        }
        (text, plain)
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 300, failure_persistence: None, ..ProptestConfig::default() })]

        /// La lectura rápida, en pedazos de cualquier tamaño, da el mismo
        /// modelo que `tobj` (los vértices en el mismo orden, los mismos
        /// índices) y las mismas cuentas que la pasada que localiza los
        /// errores; lo que no sabe leer lo deja a `tobj`.
        #[test]
        fn la_lectura_rapida_da_lo_mismo_que_tobj(
            lines in proptest::collection::vec(line(), 1..120),
            odd in any::<bool>(),
            chunk in 1usize..200,
        ) {
            let (text, plain) = text_of(&lines, odd);
            let fast = read_plain(&text, chunk);
            let has_face = text.lines().any(|l| l.starts_with("f "));
            if plain && has_face {
                prop_assert!(fast.is_some(), "no leyó rápido un OBJ de sólo v y f:\n{text}");
            }
            if let Some((counts, model)) = fast {
                prop_assert!(plain, "leyó rápido lo que no debía:\n{text}");
                let models = with_tobj(&text).expect("tobj lo lee");
                prop_assert_eq!(models.len(), 1);
                let m = &models[0].mesh;
                prop_assert_eq!(&model.mesh.positions, &m.positions);
                prop_assert_eq!(&model.mesh.indices, &m.indices);
                prop_assert!(model.mesh.normals.is_empty() && model.mesh.texcoords.is_empty());
                let checked = check_obj(&text, "m.obj").expect("la pasada lo acepta");
                prop_assert_eq!(counts.vertices, checked.vertices);
                prop_assert_eq!(counts.triangles, checked.triangles);
            }
        }
    }
}
