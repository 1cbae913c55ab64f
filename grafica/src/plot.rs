//! Las gráficas en SVG: error contra tiempo, log-log, una curva por método,
//! hechas para leerse a 750 píxeles de ancho (el del libro).
//!
//! Una gráfica por panel y por medida del error: `grafica.svg` (muestreo,
//! RMSE), `grafica-recursion.svg` (recursión, RMSE) y sus versiones con FLIP
//! (`grafica-flip.svg`, `grafica-flip-recursion.svg`). En cada una, una fila
//! por escena; cada curva tiene su color y su forma de marca, cada punto dice
//! su ajuste (N, el umbral, la profundidad o el nivel de poda) y la leyenda
//! va a la derecha, fuera de los datos.
//!
//! Se dibujan a partir de [`Figure`]: la de un experimento recién medido
//! ([`Figure::from_study`]) o la que se lee de `datos.csv` ([`from_csv`]),
//! para redibujar sin volver a medir. Sin fuentes del sistema: el SVG lleva
//! el texto y lo dibuja el navegador.

use std::path::Path;

use plotters::coord::Shift;
use plotters::prelude::*;

use crate::experiment::{
    ADAPTIVE_FINE, ADAPTIVE_THRESHOLD, CUTOFF, CUTOFF_SCENE, DEPTH, GRID, JITTERED, Panel, Study,
    THESIS_SPHERE,
};
use crate::report::curve;

/// El ancho de las gráficas, en píxeles: el de una página del libro.
pub const WIDTH: u32 = 750;
/// El alto de cada fila (una escena).
const ROW_HEIGHT: u32 = 330;
/// El ancho de la leyenda, a la derecha de cada fila.
const LEGEND_WIDTH: u32 = 190;

/// Qué error va en el eje vertical.
#[derive(Debug, Clone, Copy)]
pub enum Metric {
    /// RMSE, en niveles de 8 bits.
    Rmse,
    /// FLIP medio.
    Flip,
}

impl Metric {
    fn value(self, point: &Point) -> f64 {
        match self {
            Metric::Rmse => point.rmse * 255.0,
            Metric::Flip => point.flip,
        }
    }

    fn label(self) -> &'static str {
        match self {
            Metric::Rmse => "RMSE (niveles de 8 bits)",
            Metric::Flip => "FLIP medio",
        }
    }
}

/// Un render medido: una marca de la gráfica.
#[derive(Debug, Clone, PartialEq)]
pub struct Point {
    /// El panel.
    pub panel: Panel,
    /// La curva.
    pub method: String,
    /// El ajuste («N = 4», «depth 3», «½ nivel»).
    pub setting: String,
    /// La profundidad máxima.
    pub depth: u32,
    /// La mediana del tiempo, en ms.
    pub time_ms: f64,
    /// RMSE (en [0, 1]).
    pub rmse: f64,
    /// FLIP medio.
    pub flip: f64,
    /// Si es lo que hace el Proyecto II con la escena tal cual.
    pub is_default: bool,
}

/// Lo que se dibuja de una escena.
#[derive(Debug, Clone, PartialEq)]
pub struct Figure {
    /// Su nombre en el CSV.
    pub id: String,
    /// Su nombre en la gráfica.
    pub title: String,
    /// El `oversampling` de la escena (el del panel de recursión).
    pub oversampling: u32,
    /// Los renders, cada curva en orden de su ajuste.
    pub points: Vec<Point>,
}

impl Figure {
    /// La figura de un experimento recién medido.
    pub fn from_study(study: &Study<'_>) -> Figure {
        let mut points = Vec::new();
        for panel in [Panel::Sampling, Panel::Recursion] {
            for &(method, _) in series(panel) {
                for row in curve(study, method) {
                    points.push(Point {
                        panel: row.panel,
                        method: row.method.to_string(),
                        setting: row.setting.clone(),
                        depth: row.depth,
                        time_ms: row.time_ms(),
                        rmse: row.metrics.rmse,
                        flip: row.metrics.flip,
                        is_default: row.is_default,
                    });
                }
            }
        }
        Figure {
            id: study.case.id.to_string(),
            title: study.case.title.to_string(),
            oversampling: study.case.scene.oversampling,
            points,
        }
    }
}

/// Los campos de una línea del CSV (RFC 4180: comillas dobles).
fn csv_fields(line: &str) -> Vec<String> {
    let mut fields = Vec::new();
    let mut field = String::new();
    let mut quoted = false;
    let mut chars = line.chars().peekable();
    while let Some(c) = chars.next() {
        match (c, quoted) {
            ('"', true) if chars.peek() == Some(&'"') => {
                field.push('"');
                chars.next();
            }
            ('"', _) => quoted = !quoted,
            (',', false) => fields.push(std::mem::take(&mut field)),
            (c, _) => field.push(c),
        }
    }
    fields.push(field);
    fields
}

/// Las figuras de un `datos.csv` escrito por `grafica`, con el título y el
/// `oversampling` de cada escena: `(id, título, oversampling)`.
pub fn from_csv(text: &str, scenes: &[(&str, &str, u32)]) -> Result<Vec<Figure>, String> {
    let mut lines = text.lines();
    let header = csv_fields(lines.next().ok_or("datos.csv está vacío")?);
    let column = |name: &str| {
        header
            .iter()
            .position(|h| h == name)
            .ok_or(format!("datos.csv no tiene la columna «{name}»"))
    };
    let (scene, panel, method, setting, depth, time, rmse, flip, default) = (
        column("escena")?,
        column("panel")?,
        column("metodo")?,
        column("ajuste")?,
        column("depth")?,
        column("tiempo_ms")?,
        column("rmse")?,
        column("flip")?,
        column("por_omision")?,
    );
    let mut figures: Vec<Figure> = scenes
        .iter()
        .map(|&(id, title, oversampling)| Figure {
            id: id.to_string(),
            title: title.to_string(),
            oversampling,
            points: Vec::new(),
        })
        .collect();
    for (n, line) in lines.enumerate().filter(|(_, l)| !l.trim().is_empty()) {
        let f = csv_fields(line);
        let at = |i: usize| {
            f.get(i)
                .map(String::as_str)
                .ok_or(format!("datos.csv, renglón {}: faltan columnas", n + 2))
        };
        let number = |i: usize| -> Result<f64, String> {
            at(i)?
                .parse()
                .map_err(|_| format!("datos.csv, renglón {}: «{}» no es un número", n + 2, f[i]))
        };
        let id = at(scene)?;
        let figure = figures.iter_mut().find(|fig| fig.id == id).ok_or(format!(
            "datos.csv, renglón {}: escena desconocida «{id}»",
            n + 2
        ))?;
        let panel = match at(panel)? {
            p if p == Panel::Sampling.id() => Panel::Sampling,
            p if p == Panel::Recursion.id() => Panel::Recursion,
            p => {
                return Err(format!(
                    "datos.csv, renglón {}: panel desconocido «{p}»",
                    n + 2
                ));
            }
        };
        figure.points.push(Point {
            panel,
            method: at(method)?.to_string(),
            setting: at(setting)?.to_string(),
            depth: number(depth)? as u32,
            time_ms: number(time)?,
            rmse: number(rmse)?,
            flip: number(flip)?,
            is_default: at(default)? == "1",
        });
    }
    Ok(figures)
}

/// Las curvas de cada panel, con su color y su marca. Los colores se
/// distinguen también en escala de grises y con daltonismo (Okabe–Ito).
fn series(panel: Panel) -> &'static [(&'static str, Style)] {
    const RED: RGBColor = RGBColor(213, 94, 0);
    const BLUE: RGBColor = RGBColor(0, 114, 178);
    const GREEN: RGBColor = RGBColor(0, 158, 115);
    const ORANGE: RGBColor = RGBColor(230, 159, 0);
    const PURPLE: RGBColor = RGBColor(204, 121, 167);
    match panel {
        Panel::Sampling => &[
            (GRID, Style(RED, Mark::Circle)),
            (JITTERED, Style(BLUE, Mark::Square)),
            (ADAPTIVE_FINE, Style(GREEN, Mark::Triangle)),
            (ADAPTIVE_THRESHOLD, Style(ORANGE, Mark::Diamond)),
            (THESIS_SPHERE, Style(PURPLE, Mark::Star)),
        ],
        Panel::Recursion => &[
            (DEPTH, Style(RED, Mark::Circle)),
            (CUTOFF, Style(BLUE, Mark::Square)),
            (CUTOFF_SCENE, Style(GREEN, Mark::Triangle)),
        ],
    }
}

/// La forma de la marca de una curva.
#[derive(Debug, Clone, Copy)]
enum Mark {
    Circle,
    Square,
    Triangle,
    Diamond,
    Star,
}

/// Color y marca de una curva.
#[derive(Debug, Clone, Copy)]
struct Style(RGBColor, Mark);

impl Style {
    /// La marca centrada en `at` (coordenadas del dibujo, en píxeles);
    /// `filled` falso la dibuja hueca (un error 0, fuera de la escala).
    fn draw<DB: DrawingBackend>(
        self,
        area: &DrawingArea<DB, Shift>,
        at: (i32, i32),
        filled: bool,
    ) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
        let Style(color, mark) = self;
        let style = if filled {
            color.filled()
        } else {
            color.stroke_width(2)
        };
        let (x, y) = at;
        let polygon = |points: &[(f64, f64)]| -> Vec<(i32, i32)> {
            points
                .iter()
                .map(|&(dx, dy)| (x + dx.round() as i32, y + dy.round() as i32))
                .collect()
        };
        let outline = |area: &DrawingArea<DB, Shift>, points: Vec<(i32, i32)>| {
            if filled {
                area.draw(&Polygon::new(points, style))
            } else {
                let mut closed = points.clone();
                closed.push(points[0]);
                area.draw(&PathElement::new(closed, style))
            }
        };
        match mark {
            Mark::Circle => area.draw(&Circle::new(at, 4, style)),
            Mark::Square => outline(
                area,
                polygon(&[(-4.0, -4.0), (4.0, -4.0), (4.0, 4.0), (-4.0, 4.0)]),
            ),
            Mark::Triangle => outline(area, polygon(&[(0.0, -5.5), (5.0, 3.5), (-5.0, 3.5)])),
            Mark::Diamond => outline(
                area,
                polygon(&[(0.0, -5.5), (5.0, 0.0), (0.0, 5.5), (-5.0, 0.0)]),
            ),
            Mark::Star => {
                let points: Vec<(f64, f64)> = (0..10)
                    .map(|k| {
                        let r = if k % 2 == 0 { 6.0 } else { 2.6 };
                        let a = std::f64::consts::PI * (k as f64 / 5.0 - 0.5);
                        (r * a.cos(), r * a.sin())
                    })
                    .collect();
                outline(area, polygon(&points))
            }
        }
    }
}

/// Lo que dice una marca junto a sí: el ajuste, corto («4» por «N = 4»,
/// «32» por «umbral 32/255», «½» por «½ nivel»).
fn short(setting: &str) -> String {
    let s = setting.trim();
    if let Some(n) = s.strip_prefix("N = ") {
        return n.to_string();
    }
    if let Some(d) = s.strip_prefix("depth ") {
        return d.to_string();
    }
    if let Some(u) = s.strip_prefix("umbral ") {
        return u.trim_end_matches("/255").to_string();
    }
    if let Some((_, fine)) = s.split_once(" → ") {
        return format!("→{fine}");
    }
    s.trim_end_matches(" nivel").to_string()
}

/// Qué dicen las etiquetas de cada curva, para la leyenda.
fn label_meaning(method: &str) -> &'static str {
    match method {
        m if m == GRID || m == JITTERED || m == THESIS_SPHERE => "etiqueta: N (N×N)",
        m if m == ADAPTIVE_FINE => "etiqueta: →F×F",
        m if m == ADAPTIVE_THRESHOLD => "etiqueta: umbral, /255",
        m if m == DEPTH || m == CUTOFF_SCENE => "etiqueta: depth",
        m if m == CUTOFF => "etiqueta: nivel",
        _ => "etiqueta: el ajuste",
    }
}

/// De qué lado de su marca va la etiqueta de un punto: cada curva tiene el
/// suyo, para que las etiquetas de dos curvas vecinas no se encimen.
#[derive(Debug, Clone, Copy)]
enum Side {
    AboveRight,
    BelowLeft,
    AboveLeft,
    BelowRight,
}

impl Side {
    /// El desplazamiento del texto (su esquina superior izquierda) desde la
    /// marca, para un texto de `chars` caracteres.
    fn offset(self, chars: usize) -> (i32, i32) {
        let width = 6 * chars as i32;
        match self {
            Side::AboveRight => (6, -16),
            Side::BelowLeft => (-6 - width, 5),
            Side::AboveLeft => (-6 - width, -16),
            Side::BelowRight => (6, 5),
        }
    }
}

/// El lado de las etiquetas de la curva `index` de su panel.
fn side(index: usize) -> Side {
    const SIDES: [Side; 5] = [
        Side::BelowLeft,
        Side::AboveRight,
        Side::AboveLeft,
        Side::BelowRight,
        Side::AboveRight,
    ];
    SIDES[index % SIDES.len()]
}

/// Marcas de un eje log legibles: sólo potencias de 10 si el intervalo es
/// ancho; también 2 y 5 si abarca una o dos décadas; pasos lineales
/// redondos si es más angosto que una década.
fn ticks(range: &std::ops::Range<f64>) -> Vec<f64> {
    let (lo, hi) = (range.start, range.end);
    let decades = (hi / lo).log10();
    let mut out = Vec::new();
    if decades >= 1.0 {
        let multiples: &[f64] = if decades > 2.5 {
            &[1.0]
        } else {
            &[1.0, 2.0, 5.0]
        };
        let mut e = lo.log10().floor() as i32;
        while 10f64.powi(e) <= hi {
            for m in multiples {
                let v = m * 10f64.powi(e);
                if v >= lo && v <= hi {
                    out.push(v);
                }
            }
            e += 1;
        }
    } else {
        // Unos cuatro pasos de 1, 2 o 5 por una potencia de 10.
        let raw = (hi - lo) / 4.0;
        let p = 10f64.powf(raw.log10().floor());
        let step = [1.0, 2.0, 5.0, 10.0]
            .iter()
            .map(|m| m * p)
            .find(|s| *s >= raw)
            .unwrap_or(10.0 * p);
        let mut v = (lo / step).ceil() * step;
        while v <= hi {
            out.push(v);
            v += step;
        }
    }
    out
}

/// El intervalo log de una lista de valores positivos, con margen.
fn range(values: impl Iterator<Item = f64>) -> std::ops::Range<f64> {
    let (lo, hi) = values
        .filter(|v| *v > 0.0 && v.is_finite())
        .fold((f64::INFINITY, 0.0_f64), |(lo, hi), v| {
            (lo.min(v), hi.max(v))
        });
    if lo.is_finite() {
        // Un margen de 10 % en escala log, y al menos media década de alto.
        let (mut lo, mut hi) = (lo / 1.25, hi * 1.25);
        if hi / lo < 3.0 {
            let mid = (lo * hi).sqrt();
            lo = mid / 3f64.sqrt();
            hi = mid * 3f64.sqrt();
        }
        lo..hi
    } else {
        1e-3..1.0
    }
}

/// Dibuja `panel` de cada figura, una fila por figura, en `path`.
pub fn chart(figures: &[Figure], panel: Panel, metric: Metric, path: &Path) -> Result<(), String> {
    let err = |e: DrawingAreaErrorKind<_>| format!("{}: {e}", path.display());
    let height = 46 + ROW_HEIGHT * figures.len() as u32;
    let root = SVGBackend::new(path, (WIDTH, height)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (title, body) = root.split_vertically(46);
    let what = match panel {
        Panel::Sampling => "muestreo del píxel",
        Panel::Recursion => "recursión",
    };
    title
        .titled(
            &format!(
                "{} contra tiempo de render, {what} (log-log; 1 hilo)",
                metric.label()
            ),
            ("sans-serif", 17),
        )
        .map_err(err)?;
    let rows = body.split_evenly((figures.len(), 1));
    for (figure, row) in figures.iter().zip(&rows) {
        let (plot, legend) = row.split_horizontally(WIDTH - LEGEND_WIDTH);
        draw_panel(&plot, &legend, figure, panel, metric)
            .map_err(|e| format!("{}: {e}", path.display()))?;
    }
    root.present().map_err(err)?;
    Ok(())
}

fn draw_panel<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    legend: &DrawingArea<DB, Shift>,
    figure: &Figure,
    panel: Panel,
    metric: Metric,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let points: Vec<&Point> = figure.points.iter().filter(|p| p.panel == panel).collect();
    let x_range = range(points.iter().map(|p| p.time_ms));
    let y_range = range(points.iter().map(|p| metric.value(p)));
    let caption = match panel {
        Panel::Sampling => figure.title.clone(),
        Panel::Recursion => format!(
            "{} (rejilla {n}×{n})",
            figure.title,
            n = figure.oversampling
        ),
    };
    let mut chart = ChartBuilder::on(area)
        .caption(caption, ("sans-serif", 14))
        .margin_left(6)
        .margin_right(14)
        .margin_top(4)
        .margin_bottom(6)
        .x_label_area_size(40)
        .y_label_area_size(58)
        .build_cartesian_2d(
            x_range.clone().log_scale().with_key_points(ticks(&x_range)),
            y_range.clone().log_scale().with_key_points(ticks(&y_range)),
        )?;
    chart
        .configure_mesh()
        .x_desc("tiempo del render (ms)")
        .y_desc(metric.label())
        .axis_desc_style(("sans-serif", 13))
        .label_style(("sans-serif", 12))
        .x_label_formatter(&tick)
        .y_label_formatter(&tick)
        .light_line_style(RGBColor(235, 235, 235))
        .bold_line_style(RGBColor(215, 215, 215))
        .draw()?;
    let base = area.get_base_pixel();
    let to_local = |(x, y): (i32, i32)| (x - base.0, y - base.1);
    let mut entries: Vec<(String, Option<Style>, &'static str)> = Vec::new();
    let mut half_level = false;
    if let Metric::Rmse = metric {
        // El objetivo de una imagen de 8 bits: medio nivel.
        if y_range.start < 0.5 && 0.5 < y_range.end {
            let gray = RGBColor(120, 120, 120);
            chart.draw_series(LineSeries::new(
                [(x_range.start, 0.5), (x_range.end, 0.5)],
                ShapeStyle::from(gray).stroke_width(1),
            ))?;
            // El nombre, a la derecha y debajo de la línea (arriba están los
            // renders peores, que suelen ser los de la izquierda).
            let at = to_local(chart.backend_coord(&(x_range.end, 0.5)));
            area.draw(&Text::new(
                "½ nivel",
                (at.0 - 44, at.1 + 3),
                ("sans-serif", 11).into_font().color(&gray),
            ))?;
            half_level = true;
        }
    }
    // Un error 0 (idéntico a la referencia) no cabe en una escala log: no
    // se dibuja (una marca en el borde de abajo se leía como un error de
    // ese tamaño); la leyenda dice desde qué ajuste cada curva da 0.
    let mut zeros: Vec<String> = Vec::new();
    for (index, &(method, style)) in series(panel).iter().enumerate() {
        let curve: Vec<&Point> = points
            .iter()
            .copied()
            .filter(|p| p.method == method)
            .collect();
        if curve.is_empty() {
            continue;
        }
        let line: Vec<(f64, f64)> = curve
            .iter()
            .filter(|p| metric.value(p) > 0.0)
            .map(|p| (p.time_ms, metric.value(p)))
            .collect();
        chart.draw_series(LineSeries::new(line, style.0.stroke_width(2)))?;
        if let Some(first) = curve.iter().find(|p| metric.value(p) == 0.0) {
            zeros.push(format!(
                "{method}: error 0 (igual a la referencia) desde {}; no cabe en la escala log",
                short(&first.setting)
            ));
        }
        for p in &curve {
            let v = metric.value(p);
            if v <= 0.0 {
                continue;
            }
            let at = to_local(chart.backend_coord(&(p.time_ms, v)));
            style.draw(area, at, true)?;
            if p.is_default {
                area.draw(&Circle::new(at, 9, BLACK.stroke_width(2)))?;
            }
            let text = short(&p.setting);
            let offset = side(index).offset(text.chars().count());
            area.draw(&Text::new(
                text,
                (at.0 + offset.0, at.1 + offset.1),
                ("sans-serif", 11).into_font().color(&style.0),
            ))?;
        }
        entries.push((method.to_string(), Some(style), label_meaning(method)));
    }
    if let Some(d) = points.iter().find(|p| p.is_default) {
        let what = match panel {
            Panel::Sampling => format!("{}, depth {}", d.setting, d.depth),
            Panel::Recursion => d.setting.clone(),
        };
        entries.push((format!("por omisión ({what})"), None, ""));
    }
    draw_legend(legend, &entries, &zeros, half_level)
}

/// La leyenda de una fila: una marca, el nombre de la curva (en dos líneas
/// si no cabe) y qué dicen sus etiquetas.
fn draw_legend<DB: DrawingBackend>(
    area: &DrawingArea<DB, Shift>,
    entries: &[(String, Option<Style>, &'static str)],
    zeros: &[String],
    half_level: bool,
) -> Result<(), DrawingAreaErrorKind<DB::ErrorType>> {
    let font = ("sans-serif", 12);
    let small = ("sans-serif", 10).into_font().color(&RGBColor(90, 90, 90));
    let mut y = 36;
    for (name, style, meaning) in entries {
        let marker_at = (12, y + 7);
        match style {
            Some(style) => {
                area.draw(&PathElement::new(
                    [(2, y + 7), (22, y + 7)],
                    style.0.stroke_width(2),
                ))?;
                style.draw(area, marker_at, true)?;
            }
            None => area.draw(&Circle::new(marker_at, 9, BLACK.stroke_width(2)))?,
        }
        for line in wrap(name, 22) {
            area.draw(&Text::new(line, (30, y), font))?;
            y += 15;
        }
        if !meaning.is_empty() {
            area.draw(&Text::new(meaning.to_string(), (30, y), small.clone()))?;
            y += 14;
        }
        y += 6;
    }
    let mut notes: Vec<&str> = Vec::new();
    if half_level {
        notes.push("línea gris: ½ nivel, el error que ya no se ve en 8 bits");
    }
    notes.extend(zeros.iter().map(String::as_str));
    for note in notes {
        for line in wrap(note, 30) {
            area.draw(&Text::new(line, (6, y), small.clone()))?;
            y += 13;
        }
        y += 4;
    }
    Ok(())
}

/// Parte `text` en líneas de a lo más `width` caracteres, por palabras.
fn wrap(text: &str, width: usize) -> Vec<String> {
    let mut lines = Vec::new();
    let mut line = String::new();
    for word in text.split_whitespace() {
        if !line.is_empty() && line.chars().count() + 1 + word.chars().count() > width {
            lines.push(std::mem::take(&mut line));
        }
        if !line.is_empty() {
            line.push(' ');
        }
        line.push_str(word);
    }
    if !line.is_empty() {
        lines.push(line);
    }
    lines
}

/// Un valor de un eje log, legible: «0.01», «2», «1e-6».
fn tick(v: &f64) -> String {
    let exponent = v.abs().log10().floor();
    if !v.is_finite() || *v == 0.0 {
        "0".to_string()
    } else if !(-3.0..4.0).contains(&exponent) {
        format!("{v:.0e}")
    } else {
        let decimals = (-exponent).max(0.0) as usize;
        let text = format!("{v:.decimals$}");
        // Un dígito más si el redondeo lo cambia mucho (0.15 → «0.1»).
        if (text.parse::<f64>().unwrap_or(0.0) - v).abs() > 0.05 * v.abs() {
            format!("{v:.prec$}", prec = decimals + 1)
        } else {
            text
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ticks_do_not_crowd_the_axis() {
        // Una década y media: 1, 2, 5 por década.
        assert_eq!(ticks(&(0.8..30.0)), vec![1.0, 2.0, 5.0, 10.0, 20.0]);
        // Seis décadas: sólo las potencias de 10.
        assert_eq!(ticks(&(3e-9..0.5)).len(), 8);
        // Menos de una década: pasos redondos.
        assert_eq!(ticks(&(14.6..17.4)), vec![15.0, 16.0, 17.0]);
    }

    #[test]
    fn settings_are_labelled_short() {
        assert_eq!(short("N = 4"), "4");
        assert_eq!(short("umbral 32/255"), "32");
        assert_eq!(short("2×2 → 8×8"), "→8×8");
        assert_eq!(short("depth 64"), "64");
        assert_eq!(short("½ nivel"), "½");
    }

    #[test]
    fn the_csv_reads_back() {
        let csv = "escena,panel,metodo,ajuste,depth,muestras_por_pixel,tiempo_ms,tiempo_min_ms,tiempo_max_ms,rmse,relmse,flip,rmse_bordes,rmse_suave,por_omision,pareto\n\
                   fig,muestreo,rejilla (tesis),N = 2,5,4.000,16.370,13.443,17.433,8.759098e-3,5.1e-4,8.3e-3,1.8e-2,4.3e-6,1,1\n\
                   fig,recursion,\"poda, depth 64\",½ nivel,64,4.000,16.2,16,17,0,0,0,0,0,0,0\n";
        let figures = from_csv(csv, &[("fig", "Una escena", 2)]).unwrap();
        assert_eq!(figures[0].points.len(), 2);
        let p = &figures[0].points[1];
        assert_eq!(
            (p.panel, p.method.as_str(), p.depth),
            (Panel::Recursion, CUTOFF, 64)
        );
        assert!(figures[0].points[0].is_default);
    }
}
