//! The extension module finds libmujoco in the `mujoco` wheel it depends on: installed side by
//! side in site-packages, `stagesim/_stagesim*.so` looks in `stagesim/../mujoco`.

fn main() {
    println!("cargo:rustc-cdylib-link-arg=-Wl,-rpath,$ORIGIN/../mujoco");
}
