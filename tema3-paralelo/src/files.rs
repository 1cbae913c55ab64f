//! Leer un archivo de entrada sin sorpresas: sólo archivos normales (una
//! FIFO o `/dev/zero` se rechazan por su tipo, antes de abrirlos), con un
//! tope de tamaño, y con nombres que se pueden mostrar en un mensaje.

use std::fmt::Write as _;
use std::io::{self, Read};
use std::path::Path;

/// Lo más largo que se muestra de un nombre de archivo en un mensaje, en
/// caracteres; lo demás se resume.
pub const MAX_SHOWN_NAME: usize = 120;

/// Lo más que se lee de un archivo de entrada (escena, malla, textura o
/// trozo): 4 GiB. La memoria que se puede usar la decide `--memoria`.
pub const MAX_FILE_BYTES: u64 = 4 << 30;

/// `text` con cada carácter de control (salvo el salto de línea) escrito
/// como `\u{1b}`: un NUL o una secuencia de escape del archivo no llegan
/// crudos a la terminal.
pub fn escape_controls(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        if c.is_control() && c != '\n' {
            let _ = write!(out, "\\u{{{:x}}}", c as u32);
        } else {
            out.push(c);
        }
    }
    out
}

/// Un nombre (de archivo, o un valor del archivo) como se muestra en un
/// mensaje: sin caracteres de control y, si mide más de
/// [`MAX_SHOWN_NAME`] caracteres, su principio y su final con cuántos medía.
pub fn shown(text: &str) -> String {
    let count = text.chars().count();
    let text = if count > MAX_SHOWN_NAME {
        let head: String = text.chars().take(60).collect();
        let tail: String = text.chars().skip(count - 40).collect();
        format!("{head}…{tail} ({count} caracteres)")
    } else {
        text.to_string()
    };
    escape_controls(&text)
}

/// El nombre de `path` para un mensaje (ver [`shown`]).
pub fn shown_path(path: &Path) -> String {
    shown(&path.to_string_lossy())
}

/// Un error del sistema de archivos, sólo en español (con el número de
/// error del sistema, si lo hay, que es lo que se busca en internet).
pub fn describe_io(e: &io::Error) -> String {
    use io::ErrorKind as K;
    let what = match e.kind() {
        K::NotFound => "no existe el archivo o la carpeta",
        K::PermissionDenied => "no hay permiso para leerlo",
        K::IsADirectory => "es una carpeta, no un archivo",
        K::NotADirectory => "una parte de la ruta no es una carpeta",
        K::InvalidData | K::UnexpectedEof => "el contenido no es válido o está incompleto",
        K::OutOfMemory => "no alcanzó la memoria",
        K::Interrupted => "la lectura se interrumpió",
        _ => "falló el sistema de archivos",
    };
    match e.raw_os_error() {
        Some(code) => format!("{what} (error {code} del sistema)"),
        None => what.to_string(),
    }
}

/// Revisa, sin abrirlo, que `path` es un archivo normal (sigue los enlaces
/// simbólicos) y devuelve su tamaño. `what` dice qué es («la malla»).
pub fn check_regular(path: &Path, what: &str) -> Result<u64, String> {
    let name = shown_path(path);
    let meta = std::fs::metadata(path)
        .map_err(|e| format!("{name}: no se pudo leer {what}: {}", describe_io(&e)))?;
    if meta.is_dir() {
        return Err(format!("{name}: es una carpeta, no un archivo ({what})"));
    }
    if !meta.is_file() {
        return Err(format!(
            "{name}: no es un archivo normal (es una FIFO, un dispositivo o un socket): {what} se lee de un archivo"
        ));
    }
    Ok(meta.len())
}

/// Lee todo `path`, que debe ser un archivo normal de a lo más `limit`
/// bytes (si crece mientras se lee, se corta y es un error).
pub fn read_limited(path: &Path, what: &str, limit: u64) -> Result<Vec<u8>, String> {
    let name = shown_path(path);
    let len = check_regular(path, what)?;
    let too_big = |len: u64| {
        format!(
            "{name}: {what} mide {len} bytes y lo más que se lee es {limit} bytes ({} MiB)",
            limit >> 20
        )
    };
    if len > limit {
        return Err(too_big(len));
    }
    let file = std::fs::File::open(path)
        .map_err(|e| format!("{name}: no se pudo abrir {what}: {}", describe_io(&e)))?;
    let mut bytes = Vec::with_capacity(len as usize);
    file.take(limit + 1)
        .read_to_end(&mut bytes)
        .map_err(|e| format!("{name}: no se pudo leer {what}: {}", describe_io(&e)))?;
    if bytes.len() as u64 > limit {
        return Err(too_big(bytes.len() as u64));
    }
    Ok(bytes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn los_caracteres_de_control_se_escapan() {
        assert_eq!(
            escape_controls("a\u{1b}[2Jb\0c\nd"),
            "a\\u{1b}[2Jb\\u{0}c\nd"
        );
    }

    #[test]
    fn un_nombre_enorme_se_resume() {
        let long = "x".repeat(5_000_000);
        let s = shown(&long);
        assert!(s.len() < 200, "{}", s.len());
        assert!(s.ends_with("(5000000 caracteres)"));
    }

    #[cfg(unix)]
    #[test]
    fn un_dispositivo_se_rechaza_sin_abrirlo() {
        let e = read_limited(Path::new("/dev/zero"), "la malla", 1 << 20).unwrap_err();
        assert!(e.contains("no es un archivo normal"), "{e}");
    }
}
