//! El programa final del cuaderno, con discos.
fn main() -> std::process::ExitCode {
    raytracer::run::<disco::Scene>("disco", "El raytracer del cuaderno, con discos.")
}
