use practica7_phong::{Line, Object3D, SceneError, SceneExtension, Warning, practica4, practica6};

use crate::magnitude_bound;

/// La profundidad por omisión (la de la tesis): 3 rebotes.
pub const DEFAULT_DEPTH: u32 = 3;
/// La profundidad más grande que se acepta: cada rebote es una llamada
/// recursiva, y más allá la contribución es invisible.
pub const MAX_DEPTH: u32 = 64;

/// La escena de la Práctica VIII: la de la VI (se lee como ella:
/// `scene.lights`, `scene.camera`…) más la profundidad, `depth N`.
#[derive(Debug, Clone)]
pub struct Scene {
    /// La escena de la Práctica VI.
    base: practica6::Scene,
    /// Rebotes máximos (`depth`); 0 es Phong sin reflejos.
    pub depth: u32,
}

practica4::extends_scene!(Scene => practica6::Scene);

impl Default for Scene {
    // ANCHOR: depth_default
    fn default() -> Scene {
        Scene {
            base: practica6::Scene::default(),
            depth: DEFAULT_DEPTH,
        }
    }
    // ANCHOR_END: depth_default
}

impl SceneExtension for Scene {
    const KEYWORDS: &'static [&'static str] = &["depth"];

    // ANCHOR: depth_keyword
    fn parse_line(
        &mut self,
        line: &Line<'_>,
        _warnings: &mut Vec<Warning>,
    ) -> Result<bool, SceneError> {
        if line.keyword() != "depth" {
            return Ok(false);
        }
        line.expect_args(1, "depth N")?;
        let depth = line.integer(0, "la profundidad")?;
        if depth > u64::from(MAX_DEPTH) {
            return Err(line.error_at(
                0,
                format!("la profundidad máxima es {MAX_DEPTH}, se encontró {depth}"),
            ));
        }
        self.depth = depth as u32;
        Ok(true)
    }
    // ANCHOR_END: depth_keyword

    /// Rechaza una escena cuyos colores pueden desbordarse (un `reflect` o
    /// una luz de 1e308): ver [`magnitude_bound`].
    fn finish(&mut self, file: &str, _warnings: &mut Vec<Warning>) -> Result<(), SceneError> {
        let transmits = self
            .objects
            .iter()
            .filter_map(|o| self.materials.get(o.material()))
            .map(|m| m.transmit);
        let Err(culprit) = magnitude_bound(&self.materials, &self.lights, transmits, self.depth)
        else {
            return Ok(());
        };
        let message = format!(
            "con estos valores, el color de un rayo puede pasar de 1e308 (infinito en un f64) y la imagen tendría píxeles sin valor: revisa el material {culprit} (color, diffuse, specular, reflect + transmit), el color de las luces y depth {}",
            self.depth
        );
        Err(match self.material_location(culprit) {
            Some(at) => SceneError::new(at.clone(), message),
            None => SceneError::in_file(file, message),
        })
    }
}
