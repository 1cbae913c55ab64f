//! `rendimiento`: el Apéndice 2 de la tesis, medido con el raytracer final.

use std::fmt::Write as _;
use std::fs;
use std::path::Path;
use std::process::Command;
use std::time::Instant;

use crate::root;

/// Las escenas del Apéndice 2 y la de referencia del Proyecto II.
const SCENES: &[&str] = &[
    "escenas/apendice2-1920x1200.txt",
    "escenas/apendice2-3840x2400.txt",
    "escenas/proyecto2-figura-3.5.6.txt",
];

/// Los rayos primarios de una escena: ancho × alto × oversampling².
fn primary_samples(text: &str) -> u64 {
    let (mut w, mut h, mut os) = (320u64, 240u64, 1u64);
    for line in text.lines() {
        let words: Vec<&str> = line.split_whitespace().collect();
        match words.as_slice() {
            ["image_size" | "size", a, b, ..] => {
                w = a.parse().unwrap_or(w);
                h = b.parse().unwrap_or(h);
            }
            ["oversampling", n, ..] => os = n.parse().unwrap_or(os),
            _ => {}
        }
    }
    w * h * os * os
}

/// La mediana de unos tiempos.
fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

/// Lo que dice la máquina de sí misma.
fn machine() -> String {
    let cpu = fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split(':').nth(1))
                .map(|s| s.trim().to_string())
        })
        .unwrap_or_else(|| "procesador desconocido".into());
    let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
    let rustc = Command::new("rustc")
        .arg("--version")
        .output()
        .map(|o| String::from_utf8_lossy(&o.stdout).trim().to_string())
        .unwrap_or_default();
    format!("{cpu}, {cores} hilos disponibles; {rustc}, perfil release")
}

pub fn rendimiento(args: &[String]) -> Result<(), String> {
    let mut runs = 3;
    let mut it = args.iter();
    while let Some(a) = it.next() {
        match a.as_str() {
            "--repeticiones" => {
                runs = it
                    .next()
                    .and_then(|v| v.parse().ok())
                    .filter(|v| *v > 0)
                    .ok_or("--repeticiones lleva un entero positivo")?;
            }
            s => return Err(format!("opción desconocida «{s}»")),
        }
    }
    let root = root();
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(&cargo)
        .current_dir(&root)
        .args(["build", "--release", "--quiet", "-p", "raytracer"])
        .status()
        .map_err(|e| format!("no se pudo ejecutar cargo: {e}"))?;
    if !status.success() {
        return Err("no compila el raytracer en modo release".into());
    }
    let exe = root.join("target/release/raytracer");
    let out_dir = root.join("target/rendimiento");
    fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads: Vec<usize> = if all > 1 { vec![1, all] } else { vec![1] };

    let mut table = String::from(
        "| escena | rayos primarios | hilos | tiempo (mediana) | rayos/s | rayos/s por hilo | aceleración |\n|---|---:|---:|---:|---:|---:|---:|\n",
    );
    for scene in SCENES {
        let text = fs::read_to_string(root.join(scene)).map_err(|e| format!("{scene}: {e}"))?;
        let samples = primary_samples(&text);
        let mut one_thread = None;
        for &n in &threads {
            let mut times = Vec::new();
            for _ in 0..runs {
                let output = out_dir.join(format!(
                    "{}.png",
                    Path::new(scene)
                        .file_stem()
                        .unwrap_or_default()
                        .to_string_lossy()
                ));
                let start = Instant::now();
                let status = Command::new(&exe)
                    .current_dir(&root)
                    .arg(scene)
                    .arg("-o")
                    .arg(&output)
                    .args(["--threads", &n.to_string()])
                    .stderr(std::process::Stdio::null())
                    .status()
                    .map_err(|e| format!("no se pudo ejecutar {}: {e}", exe.display()))?;
                if !status.success() {
                    return Err(format!("{scene}: el raytracer falló"));
                }
                times.push(start.elapsed().as_secs_f64());
            }
            let t = median(times);
            let base = *one_thread.get_or_insert(t);
            let rate = samples as f64 / t;
            let row = format!(
                "| `{}` | {} | {n} | {t:.3} s | {:.2} M | {:.2} M | {:.2}× |",
                Path::new(scene)
                    .file_name()
                    .unwrap_or_default()
                    .to_string_lossy(),
                samples,
                rate / 1e6,
                rate / n as f64 / 1e6,
                base / t
            );
            println!("{row}");
            let _ = writeln!(table, "{row}");
        }
    }
    let page = format!(
        "<!-- Generado por `cargo xtask rendimiento`; no lo edites a mano. -->\n\n\
         Máquina: {}. Cada tiempo es la mediana de {runs} ejecuciones completas del\n\
         programa `raytracer` (leer la escena, renderizar y escribir el PNG).\n\n{table}",
        machine()
    );
    let dest = root.join("docs/libro/rendimiento-datos.md");
    fs::write(&dest, page).map_err(|e| format!("{}: {e}", dest.display()))?;
    println!("\nTabla escrita en {}", dest.display());
    Ok(())
}
