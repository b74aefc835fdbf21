//! Renders every static figure and the HTML report for a synthetic scene into a folder:
//! `cargo run -p viz --example sample_figures -- [OUT_DIR] [WIDTH HEIGHT]`
//! (default `target/viz-sample`, 1600 × 1200 px).

use std::path::PathBuf;

use viz::*;

#[path = "../tests/common/mod.rs"]
mod common;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let out = PathBuf::from(
        args.first()
            .cloned()
            .unwrap_or_else(|| "target/viz-sample".into()),
    );
    let size = match (args.get(1), args.get(2)) {
        (Some(w), Some(h)) => (w.parse()?, h.parse()?),
        _ => PAPER_SIZE,
    };
    std::fs::create_dir_all(&out)?;
    let dem = common::dem(200, 5.0);
    let sets = common::path_sets(&dem, 40);
    let scene = common::scene(&dem, &sets);
    let front = common::front(&sets[0]);
    let curves = common::curves();
    let cmp = common::comparison(&sets);
    let figs = [
        ("fig11_3d", figure_3d(&scene)),
        ("fig12_top", figure_top(&scene)),
        ("fig13_side", figure_side(&scene)),
        ("fig14_front", figure_front(&front)),
        ("convergence", figure_convergence(&curves)),
        ("fig15_comparison", figure_front_comparison(&cmp)),
    ];
    for (name, fig) in figs {
        for format in [Format::Png, Format::Svg] {
            let t = std::time::Instant::now();
            let path = out.join(format!("{name}.{}", format.extension()));
            write_figure(&path, &fig, format, size)?;
            println!(
                "{} ({} bytes, {:.2} s)",
                path.display(),
                std::fs::metadata(&path)?.len(),
                t.elapsed().as_secs_f64()
            );
        }
    }
    let path = out.join("report.html");
    write_report(&path, &common::report(&scene, sets))?;
    println!(
        "{} ({} bytes)",
        path.display(),
        std::fs::metadata(&path)?.len()
    );
    Ok(())
}
