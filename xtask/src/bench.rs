//! `rendimiento`: el Apéndice 2 de la tesis, medido con el raytracer final,
//! al lado de POV-Ray (si está instalado) y con el dragón de Stanford
//! completo (si están las mallas de `../shared/datos/mallas`).

use std::fmt::Write as _;
use std::fs;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::Instant;

use crate::root;

/// Las escenas del Apéndice 2 y la de referencia del Proyecto II.
const SCENES: &[&str] = &[
    "escenas/apendice2-1920x1200.txt",
    "escenas/apendice2-3840x2400.txt",
    "escenas/proyecto2-figura-3.5.6.txt",
];

/// La escena del dragón completo (871 414 triángulos), visto entero a
/// 1920×1200; se escribe junto a la malla descomprimida.
const DRAGON_SCENE: &str = "\
# El dragón de Stanford completo (871 414 triángulos), visto entero.
# Escrita por `cargo xtask rendimiento`.
image_size 1920 1200
field_of_view 40
depth 1
oversampling 1
camera_position 0.05 0.2 0.33
camera_look -0.006 0.122 -0.005
camera_up 0 1 0
mesh 0 dragon.obj
light point 0.5 1.0 1.0 1.0 1.0 1.0
light ambient 0 0 0 0.15 0.15 0.15
material 0.85 0.7 0.45 0.9 0.4 20 0 0 0
";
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

/// El nombre de archivo de una ruta, para las tablas.
fn file_name(path: &Path) -> String {
    path.file_name()
        .unwrap_or_default()
        .to_string_lossy()
        .into_owned()
}

/// Ejecuta `program` con `args` en `dir`, sin mostrar lo que escribe, y
/// devuelve los segundos que tardó; un error si falla.
fn timed(program: &Path, args: &[&str], dir: &Path) -> Result<f64, String> {
    let start = Instant::now();
    let status = Command::new(program)
        .current_dir(dir)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .map_err(|e| format!("no se pudo ejecutar {}: {e}", program.display()))?;
    if !status.success() {
        return Err(format!("{} {}: falló", program.display(), args.join(" ")));
    }
    Ok(start.elapsed().as_secs_f64())
}

/// Los argumentos del programa final para renderizar `scene` en `output`
/// con `threads` hilos.
fn render_args(scene: &Path, output: &Path, threads: usize) -> [String; 5] {
    [
        scene.to_string_lossy().into_owned(),
        "-o".into(),
        output.to_string_lossy().into_owned(),
        "--threads".into(),
        threads.to_string(),
    ]
}

/// Las líneas `clave=valor` que imprime un programa de `medidas`.
fn key_values(program: &Path, args: &[&str], dir: &Path) -> Result<Vec<(String, f64)>, String> {
    let output = Command::new(program)
        .current_dir(dir)
        .args(args)
        .stderr(Stdio::null())
        .output()
        .map_err(|e| format!("no se pudo ejecutar {}: {e}", program.display()))?;
    if !output.status.success() {
        return Err(format!("{} {}: falló", program.display(), args.join(" ")));
    }
    Ok(parse_key_values(&String::from_utf8_lossy(&output.stdout)))
}

/// Las líneas `clave=valor` de un texto, las que tienen un número.
fn parse_key_values(text: &str) -> Vec<(String, f64)> {
    text.lines()
        .filter_map(|l| l.split_once('='))
        .filter_map(|(k, v)| Some((k.to_string(), v.parse().ok()?)))
        .collect()
}

fn value(values: &[(String, f64)], key: &str) -> f64 {
    values
        .iter()
        .find(|(k, _)| k == key)
        .map_or(f64::NAN, |(_, v)| *v)
}

/// `true` si `povray` está en el PATH.
fn has_povray() -> bool {
    Command::new("povray")
        .arg("--version")
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok()
}

/// El tamaño de la imagen y el oversampling de una escena.
fn image_and_oversampling(text: &str) -> (u64, u64, u64) {
    let samples = primary_samples(text);
    let (mut w, mut h) = (320u64, 240u64);
    for line in text.lines() {
        if let ["image_size" | "size", a, b, ..] = line.split_whitespace().collect::<Vec<_>>()[..] {
            w = a.parse().unwrap_or(w);
            h = b.parse().unwrap_or(h);
        }
    }
    let os = ((samples / (w * h)) as f64).sqrt().round() as u64;
    (w, h, os.max(1))
}

pub fn rendimiento(args: &[String]) -> Result<(), String> {
    let root = root();
    let mut runs = 3;
    let mut meshes = root.join("../shared/datos/mallas");
    let mut povray = true;
    let mut only_dragon = false;
    let mut chart = false;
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
            "--mallas" => {
                meshes = PathBuf::from(it.next().ok_or("--mallas lleva una carpeta")?);
            }
            "--sin-povray" => povray = false,
            "--solo-dragon" => only_dragon = true,
            "--estructuras" => chart = true,
            s => return Err(format!("opción desconocida «{s}»")),
        }
    }
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(&cargo)
        .current_dir(&root)
        .args([
            "build",
            "--release",
            "--quiet",
            "-p",
            "raytracer",
            "-p",
            "medidas",
        ])
        .status()
        .map_err(|e| format!("no se pudo ejecutar cargo: {e}"))?;
    if !status.success() {
        return Err("no compilan el raytracer y las medidas en modo release".into());
    }
    let bin = |name: &str| root.join("target/release").join(name);
    let exe = bin("raytracer");
    if chart {
        // La gráfica de las estructuras (con obvhs y Embree) sobre las
        // escenas de la tesis, las mallas y los dos dragones grandes.
        // En la página «Velocidad»: la del tema 4.4 se queda como está.
        let mut big: Vec<String> = vec!["--salida".into(), "docs/libro/velocidad".into()];
        big.extend(
            ["dragon_res2.obj.gz", "dragon.obj.gz"]
                .iter()
                .map(|m| meshes.join(m))
                .filter(|m| m.exists())
                .map(|m| m.to_string_lossy().into_owned()),
        );
        let status = Command::new(bin("estructuras"))
            .current_dir(&root)
            .args(&big)
            .status()
            .map_err(|e| format!("no se pudo ejecutar estructuras: {e}"))?;
        if !status.success() {
            return Err("la gráfica de las estructuras falló".into());
        }
        return Ok(());
    }
    let out_dir = root.join("target/rendimiento");
    fs::create_dir_all(&out_dir).map_err(|e| e.to_string())?;
    let all = std::thread::available_parallelism().map_or(1, |n| n.get());
    let threads: Vec<usize> = if all > 1 { vec![1, all] } else { vec![1] };
    let povray = povray && !only_dragon && has_povray();

    // El dragón completo, si están las mallas.
    let mut scenes: Vec<PathBuf> = if only_dragon {
        Vec::new()
    } else {
        SCENES.iter().map(|s| root.join(s)).collect()
    };
    let dragon_gz = meshes.join("dragon.obj.gz");
    let dragon = if dragon_gz.exists() {
        let obj = out_dir.join("dragon.obj");
        let (from, to) = (dragon_gz.to_string_lossy(), obj.to_string_lossy());
        timed(&bin("desempacar"), &[&from, &to], &root)?;
        let scene = out_dir.join("dragon-1920x1200.txt");
        fs::write(&scene, DRAGON_SCENE).map_err(|e| format!("{}: {e}", scene.display()))?;
        scenes.push(scene.clone());
        Some(scene)
    } else {
        println!(
            "(no está {}: las filas del dragón se omiten; usa --mallas CARPETA)",
            dragon_gz.display()
        );
        None
    };

    let mut table = String::from(
        "| escena | rayos primarios | hilos | tiempo (mediana) | rayos/s | rayos/s por hilo | aceleración |\n|---|---:|---:|---:|---:|---:|---:|\n",
    );
    let mut one_thread_time = Vec::new();
    let whole_program: &[PathBuf] = if only_dragon { &[] } else { &scenes };
    for scene in whole_program {
        let text = fs::read_to_string(scene).map_err(|e| format!("{}: {e}", scene.display()))?;
        let samples = primary_samples(&text);
        let output = out_dir.join(format!(
            "{}.png",
            scene.file_stem().unwrap_or_default().to_string_lossy()
        ));
        // Las corridas de uno y de dos hilos, intercaladas (1, 2, 1, 2…):
        // si la máquina se frena un rato, se frenan las dos, y el cociente
        // de las medianas se mueve menos que los segundos.
        let mut times = vec![Vec::new(); threads.len()];
        for _ in 0..runs {
            for (&n, times) in threads.iter().zip(&mut times) {
                let args = render_args(scene, &output, n);
                let args: Vec<&str> = args.iter().map(String::as_str).collect();
                times.push(timed(&exe, &args, &root)?);
            }
        }
        let mut base = None;
        for (&n, times) in threads.iter().zip(times) {
            let t = median(times);
            let base = *base.get_or_insert(t);
            if n == 1 {
                one_thread_time.push((scene.clone(), t, output.clone()));
            }
            let rate = samples as f64 / t;
            let row = format!(
                "| `{}` | {} | {n} | {t:.3} s | {:.2} M | {:.2} M | {:.2}× |",
                file_name(scene),
                samples,
                rate / 1e6,
                rate / n as f64 / 1e6,
                base / t
            );
            println!("{row}");
            let _ = writeln!(table, "{row}");
        }
    }

    // Al lado de POV-Ray: la misma escena (medidas/a_povray), un hilo.
    let mut peers = String::new();
    if povray {
        peers.push_str(
            "| escena | programa | tiempo (mediana, 1 hilo) | muestras/s | diferencia con el cuaderno |\n|---|---|---:|---:|---|\n",
        );
        let chosen: Vec<&(PathBuf, f64, PathBuf)> = one_thread_time
            .iter()
            .filter(|(s, ..)| s.ends_with("apendice2-1920x1200.txt") || Some(s) == dragon.as_ref())
            .collect();
        for (scene, ours, our_png) in chosen {
            let text = fs::read_to_string(scene).map_err(|e| e.to_string())?;
            let samples = primary_samples(&text);
            let (w, h, os) = image_and_oversampling(&text);
            let stem = scene
                .file_stem()
                .unwrap_or_default()
                .to_string_lossy()
                .into_owned();
            let pov = out_dir.join(format!("{stem}.pov"));
            let pov_png = out_dir.join(format!("{stem}-povray.png"));
            let (s, p) = (scene.to_string_lossy(), pov.to_string_lossy());
            timed(&bin("a_povray"), &[&s, &p], &root)?;
            let mut args = vec![
                format!("+I{}", pov.display()),
                format!("+O{}", pov_png.display()),
                format!("+W{w}"),
                format!("+H{h}"),
                "+FN".into(),
                "-D".into(),
                "-V".into(),
                "+WT1".into(),
                "File_Gamma=1.0".into(),
            ];
            if os > 1 {
                args.extend(["+AM1".into(), "+A0.0".into(), format!("+R{os}")]);
            } else {
                args.push("-A".into());
            }
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            let mut times = Vec::new();
            for _ in 0..runs {
                times.push(timed(Path::new("povray"), &args, &root)?);
            }
            let theirs = median(times);
            let diff = key_values(
                &bin("comparar"),
                &[&our_png.to_string_lossy(), &pov_png.to_string_lossy()],
                &root,
            )?;
            let name = file_name(scene);
            for (program, t, note) in [
                ("cuaderno (`raytracer`)", *ours, "—".to_string()),
                (
                    "POV-Ray 3.7",
                    theirs,
                    format!(
                        "RMSE {:.2} niveles; {:.2} % de los píxeles a más de 8",
                        value(&diff, "rmse"),
                        value(&diff, "lejanos_pct")
                    ),
                ),
            ] {
                let row = format!(
                    "| `{name}` | {program} | {t:.3} s | {:.2} M | {note} |",
                    samples as f64 / t / 1e6
                );
                println!("{row}");
                let _ = writeln!(peers, "{row}");
            }
        }
    } else {
        peers.push_str(
            "POV-Ray no está instalado en esta máquina (`apt-get install povray`): no se midió.\n",
        );
    }

    // La malla grande: lectura, construcción de la BVH y rayos primarios.
    let mut mesh_table = String::new();
    if let Some(scene) = &dragon {
        mesh_table.push_str(
            "| escena | estructura | triángulos | lectura del OBJ | construcción | rayos primarios, 1 hilo (reloj) | (procesador) | pico de memoria |\n|---|---|---:|---:|---:|---:|---:|---:|\n",
        );
        let rays_file = out_dir.join("rayos-dragon.bin");
        let mut samples = Vec::new();
        for run in 0..runs {
            // La primera vez escribe también los rayos para Embree.
            let mut args = vec![scene.to_string_lossy().into_owned()];
            if run == 0 {
                args.push(rays_file.to_string_lossy().into_owned());
            }
            let args: Vec<&str> = args.iter().map(String::as_str).collect();
            samples.push(key_values(&bin("malla"), &args, &root)?);
        }
        let med = |key: &str| median(samples.iter().map(|v| value(v, key)).collect());
        // Embree 4 (embreex, de PyPI) con los mismos rayos, si está.
        let obj = out_dir.join("dragon.obj");
        let embree = embree_runs(&root, &obj, &rays_file, runs);
        let emb = |key: &str| {
            embree.as_ref().ok().map_or(f64::NAN, |v| {
                median(v.iter().map(|s| value(s, key)).collect())
            })
        };
        let mut rows = vec![
            format!(
                "| `{}` | cuaderno (BVH del tema 4.4) | {:.0} | {:.2} s | {:.2} s | {:.2} M/s | {:.2} M/s | {:.0} MiB |",
                file_name(scene),
                med("triangulos"),
                med("lectura_s"),
                med("construccion_s"),
                med("mrayos_s"),
                med("mrayos_cpu_s"),
                med("pico_mib")
            ),
            format!(
                "| `{}` | `rapido` (BVH de 4, cajas f32), mismos rayos | {:.0} | — | {:.2} s | {:.2} M/s | {:.2} M/s | — |",
                file_name(scene),
                med("triangulos"),
                med("rapido_construccion_s"),
                med("rapido_mrayos_s"),
                med("rapido_mrayos_cpu_s"),
            ),
            format!(
                "| `{}` | obvhs 0.4 (CWBVH), mismos rayos | {:.0} | — | {:.2} s | {:.2} M/s | {:.2} M/s | — |",
                file_name(scene),
                med("triangulos"),
                med("obvhs_construccion_s"),
                med("obvhs_mrayos_s"),
                med("obvhs_mrayos_cpu_s"),
            ),
        ];
        match &embree {
            Ok(_) => rows.push(format!(
                "| `{}` | Embree 4 (embreex), mismos rayos | {:.0} | — | {:.2} s | {:.2} M/s | {:.2} M/s | — |",
                file_name(scene),
                emb("embree_triangulos"),
                emb("embree_construccion_s"),
                emb("embree_mrayos_s"),
                emb("embree_mrayos_cpu_s"),
            )),
            Err(note) => println!("(Embree no se midió: {note})"),
        }
        // Lo mismo en CSV, para el capítulo «Velocidad».
        let mut csv = String::from("mundo,construccion_s,mrayos_s,mrayos_cpu_s,iguales_pct\n");
        for (name, build, rate, cpu, same) in [
            (
                "cuaderno",
                med("construccion_s"),
                med("mrayos_s"),
                med("mrayos_cpu_s"),
                100.0,
            ),
            (
                "rapido",
                med("rapido_construccion_s"),
                med("rapido_mrayos_s"),
                med("rapido_mrayos_cpu_s"),
                med("rapido_iguales_pct"),
            ),
            (
                "obvhs",
                med("obvhs_construccion_s"),
                med("obvhs_mrayos_s"),
                med("obvhs_mrayos_cpu_s"),
                med("iguales_pct"),
            ),
            (
                "embree",
                emb("embree_construccion_s"),
                emb("embree_mrayos_s"),
                emb("embree_mrayos_cpu_s"),
                f64::NAN,
            ),
        ] {
            let _ = writeln!(csv, "{name},{build:.3},{rate:.3},{cpu:.3},{same:.3}");
        }
        let csv_path = root.join("docs/libro/velocidad-datos.csv");
        fs::write(&csv_path, csv).map_err(|e| format!("{}: {e}", csv_path.display()))?;
        println!("CSV escrito en {}", csv_path.display());
        whole_dragon(&root, &out_dir, scene, runs, med("mrayos_s"))?;
        for row in rows {
            println!("{row}");
            mesh_table.push_str(&row);
            mesh_table.push('\n');
        }
        let _ = writeln!(
            mesh_table,
            "\nLos dos dan el mismo choque (o ninguno) en el {:.3} % de una muestra de uno de\n\
             cada 16 rayos (distancias iguales a 10⁻⁴ relativo: obvhs calcula en `f32`).",
            med("iguales_pct")
        );
    }

    let page = format!(
        "<!-- Generado por `cargo xtask rendimiento`; no lo edites a mano. -->\n\n\
         Máquina: {}. Cada tiempo es la mediana de {runs} ejecuciones completas del\n\
         programa (leer la escena, renderizar y escribir el PNG).\n\n{table}\n\
         **Al lado de POV-Ray**, con la misma escena traducida por\n\
         `medidas/src/bin/a_povray.rs` (la misma cámara, las mismas muestras por\n\
         píxel, un hilo):\n\n{peers}\n{}",
        machine(),
        if mesh_table.is_empty() {
            String::new()
        } else {
            format!(
                "**La malla grande** (`medidas/src/bin/malla.rs`: sólo el choque más\n\
                 cercano de un rayo por píxel, sin sombrear, en un hilo; el pico de\n\
                 memoria es el del proceso con la escena, la malla y la BVH, antes de\n\
                 construir la de obvhs):\n\n{mesh_table}"
            )
        }
    );
    if only_dragon {
        // Sólo la malla: la página de rendimiento no se toca.
        return Ok(());
    }
    let dest = root.join("docs/libro/rendimiento-datos.md");
    fs::write(&dest, page).map_err(|e| format!("{}: {e}", dest.display()))?;
    println!("\nTabla escrita en {}", dest.display());
    Ok(())
}

/// Ejecuta `program args` bajo `/usr/bin/time` (si está): los segundos que
/// tardó, su pico de memoria residente en MiB y los segundos de procesador
/// que usó entre todos sus hilos (`NaN` sin `/usr/bin/time`).
fn timed_peak(program: &Path, args: &[&str], dir: &Path) -> Result<(f64, f64, f64), String> {
    let time = Path::new("/usr/bin/time");
    if !time.exists() {
        return Ok((timed(program, args, dir)?, f64::NAN, f64::NAN));
    }
    let start = Instant::now();
    let output = Command::new(time)
        .current_dir(dir)
        .args(["-f", "pico_kib=%M\nusuario_s=%U\nsistema_s=%S"])
        .arg(program)
        .args(args)
        .stdout(Stdio::null())
        .output()
        .map_err(|e| format!("no se pudo ejecutar /usr/bin/time: {e}"))?;
    let seconds = start.elapsed().as_secs_f64();
    if !output.status.success() {
        return Err(format!("{} {}: falló", program.display(), args.join(" ")));
    }
    let values = parse_key_values(&String::from_utf8_lossy(&output.stderr));
    let cpu = value(&values, "usuario_s") + value(&values, "sistema_s");
    Ok((seconds, value(&values, "pico_kib") / 1024.0, cpu))
}

/// La mediana, el mínimo y el máximo de unos tiempos.
fn spread(v: &[f64]) -> (f64, f64, f64) {
    let lo = v.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = v.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    (median(v.to_vec()), lo, hi)
}

/// La carga media de un minuto de la máquina (`/proc/loadavg`).
fn load_average() -> f64 {
    fs::read_to_string("/proc/loadavg")
        .ok()
        .and_then(|t| t.split_whitespace().next()?.parse().ok())
        .unwrap_or(f64::NAN)
}

/// El programa final entero sobre el dragón completo: a
/// 1920×1200 y a 3840×2400, en uno y en dos hilos, `runs` veces cada uno
/// (con su pico de memoria, de `/usr/bin/time`), y sus fases
/// (`medidas/src/bin/fases.rs`). `traversal` son los M rayos primarios/s
/// de la BVH sola en el mismo run (`malla`). Escribe
/// `docs/libro/velocidad-programa.csv`: una `medida` por fila, con su
/// mediana, su mínimo y su máximo.
fn whole_dragon(
    root: &Path,
    out_dir: &Path,
    scene: &Path,
    runs: usize,
    traversal: f64,
) -> Result<(), String> {
    let big = out_dir.join("dragon-3840x2400.txt");
    let text = DRAGON_SCENE.replace("image_size 1920 1200", "image_size 3840 2400");
    fs::write(&big, text).map_err(|e| format!("{}: {e}", big.display()))?;
    let exe = root.join("target/release/raytracer");
    let fases = root.join("target/release/fases");
    let png = out_dir.join("dragon-programa.png");
    let mut rows: Vec<(String, (f64, f64, f64))> = Vec::new();
    let load_before = load_average();
    // Uno y dos hilos intercalados en cada repetición (ver `rendimiento`).
    for (name, path) in [("1920", scene), ("3840", big.as_path())] {
        let mut measured = [(); 2].map(|_| (Vec::new(), Vec::new(), Vec::new()));
        for _ in 0..runs {
            for (threads, (times, peaks, cpus)) in [1, 2].into_iter().zip(&mut measured) {
                let args = render_args(path, &png, threads);
                let args: Vec<&str> = args.iter().map(String::as_str).collect();
                let (t, peak, cpu) = timed_peak(&exe, &args, root)?;
                times.push(t);
                peaks.push(peak);
                cpus.push(cpu);
            }
        }
        for (threads, (times, peaks, cpus)) in [1, 2].into_iter().zip(&measured) {
            rows.push((format!("programa_{name}_{threads}h_s"), spread(times)));
            rows.push((format!("cpu_{name}_{threads}h_s"), spread(cpus)));
            rows.push((format!("pico_{name}_{threads}h_mib"), spread(peaks)));
        }
    }
    let mut by_threads = [Vec::new(), Vec::new()];
    for _ in 0..runs {
        for (threads, samples) in [1, 2].into_iter().zip(&mut by_threads) {
            let t = threads.to_string();
            samples.push(key_values(&fases, &[&scene.to_string_lossy(), &t], root)?);
        }
    }
    for (threads, samples) in [1, 2].into_iter().zip(&by_threads) {
        for phase in ["lectura", "mundo", "render", "png"] {
            let key = format!("{phase}_s");
            let v: Vec<f64> = samples.iter().map(|s| value(s, &key)).collect();
            rows.push((format!("{phase}_{threads}h_s"), spread(&v)));
        }
    }
    fn get(rows: &[(String, (f64, f64, f64))], key: &str) -> f64 {
        rows.iter()
            .find(|(k, _)| k == key)
            .map_or(f64::NAN, |r| r.1.0)
    }
    // La pendiente entre los dos tamaños quita lo que no depende de la
    // imagen (leer, construir): los rayos primarios de más entre el tiempo
    // de más.
    let extra_rays = (3840.0 * 2400.0 - 1920.0 * 1200.0) / 1e6;
    for threads in [1, 2] {
        let slope = extra_rays
            / (get(&rows, &format!("programa_3840_{threads}h_s"))
                - get(&rows, &format!("programa_1920_{threads}h_s")));
        rows.push((
            format!("pendiente_{threads}h_mrayos_s"),
            (slope, slope, slope),
        ));
    }
    let g = |key: &str| get(&rows, key);
    let derived = [
        (
            "aceleracion_1920",
            g("programa_1920_1h_s") / g("programa_1920_2h_s"),
        ),
        ("recorrido_mrayos_s", traversal),
        (
            "recorrido_entre_pendiente",
            traversal / g("pendiente_1h_mrayos_s"),
        ),
        (
            "render_1920_1h_mrayos_s",
            1920.0 * 1200.0 / 1e6 / g("render_1h_s"),
        ),
        (
            "recorrido_entre_render",
            traversal * g("render_1h_s") / (1920.0 * 1200.0 / 1e6),
        ),
        ("fijo_2h_s", g("lectura_2h_s") + g("mundo_2h_s")),
        ("fijo_1h_s", g("lectura_1h_s") + g("mundo_1h_s")),
        ("carga_antes", load_before),
        ("carga_despues", load_average()),
    ];
    for (key, v) in derived {
        rows.push((key.to_string(), (v, v, v)));
    }
    let mut csv = String::from("medida,valor,min,max\n");
    for (key, (v, lo, hi)) in &rows {
        let _ = writeln!(csv, "{key},{v:.3},{lo:.3},{hi:.3}");
        println!("{key}: {v:.3} (de {lo:.3} a {hi:.3})");
    }
    let csv_path = root.join("docs/libro/velocidad-programa.csv");
    fs::write(&csv_path, csv).map_err(|e| format!("{}: {e}", csv_path.display()))?;
    println!("CSV escrito en {}", csv_path.display());
    Ok(())
}

/// Embree 4 con los rayos del dragón (`medidas/embree.py`), `runs` veces;
/// un error con la razón si falta Python o el paquete `embreex` (no es parte
/// de las pruebas: sólo un par de la medición).
fn embree_runs(
    root: &Path,
    obj: &Path,
    rays: &Path,
    runs: usize,
) -> Result<Vec<Vec<(String, f64)>>, String> {
    let script = root.join("medidas/embree.py");
    let mut all = Vec::new();
    for _ in 0..runs {
        let output = Command::new("python3")
            .current_dir(root)
            .arg(&script)
            .arg(obj)
            .arg(rays)
            .output()
            .map_err(|e| format!("no se pudo ejecutar python3: {e}"))?;
        if output.status.code() == Some(3) {
            return Err("falta el paquete embreex (pip install embreex)".into());
        }
        if !output.status.success() {
            return Err(format!(
                "medidas/embree.py falló: {}",
                String::from_utf8_lossy(&output.stderr).trim()
            ));
        }
        all.push(parse_key_values(&String::from_utf8_lossy(&output.stdout)));
    }
    Ok(all)
}
