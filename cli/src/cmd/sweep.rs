//! `stagesim sweep SWEEP.toml --out DIR`: a trade study over scenario keys
//! (`review::sweep`), the points in parallel with a progress bar; one table, `DIR/sweep.csv` and
//! `DIR/sweep.parquet` (a row per point: its index, the varied keys, each figure of merit and the
//! point's error if any), and a trade plot per figure of merit, `DIR/sweep_<name>.png`.

use crate::Context;
use crate::plot::Chart;
use crate::table::sig;
use anyhow::{Context as _, Result, bail};
use parquet::basic::{ConvertedType, Repetition, Type as Physical};
use parquet::data_type::{BoolType, ByteArray, ByteArrayType, DoubleType, Int64Type};
use parquet::file::properties::WriterProperties;
use parquet::file::writer::SerializedFileWriter;
use parquet::schema::types::Type;
use review::sweep::{self, SweepSpec, Table};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Figures of merit plotted at most (one PNG each).
const MAX_PLOTS: usize = 24;

/// A trade study: the same analyses at every point of a grid or a Latin-hypercube sample over
/// scenario keys; DIR/sweep.csv, DIR/sweep.parquet and a trade plot per figure of merit (needs
/// --out DIR).
///
/// The spec, e.g.:
///
///   analyses = ["mission"]
///   collect = ["mission.sizing.system_mass_kg", "mission.success.probability"]
///   [vary]
///   "stages.count" = [4, 6, 8, 10]
///   [sample]            # optional: a Latin hypercube (with [vary]: at every grid point)
///   points = 50
///   seed = 1
///   [sample.ranges]
///   "thruster.throttle" = [0.5, 1.0]
///   [options.mission]   # the analysis' flags
///   mc_samples = 20000
///
/// Every point is the scenario with its values as `--set` overrides; a point that fails keeps
/// its row, with the reason in the `error` column. Without `collect`, each analysis gives its
/// usual figures of merit (README "Trade studies"). Columns: point, the grid's keys, the
/// sample's keys (each in alphabetical order), the figures of merit, error.
#[derive(Debug, clap::Args)]
#[command(verbatim_doc_comment)]
pub struct Args {
    /// The sweep spec (TOML).
    #[arg(value_name = "SWEEP.toml")]
    spec: PathBuf,
}

/// Runs the subcommand.
pub fn run(args: &Args, ctx: &Context) -> Result<()> {
    let Some(dir) = ctx.out_dir()? else {
        bail!(
            "`stagesim sweep` needs --out DIR, the folder sweep.csv, sweep.parquet and the plots go to"
        );
    };
    let text = std::fs::read_to_string(&args.spec)
        .with_context(|| format!("reading the sweep spec {}", args.spec.display()))?;
    let spec = SweepSpec::from_toml(&text).with_context(|| args.spec.display().to_string())?;
    let points = spec.points(&ctx.scenario).with_context(|| args.spec.display().to_string())?;
    let bar = crate::progress::bar(points.len() as u64, "sweep", "points", ctx.json);
    let table = sweep::run(&ctx.scenario, &spec, &|n| bar.set_position(n as u64))
        .with_context(|| args.spec.display().to_string())?;
    bar.finish_and_clear();
    std::fs::write(dir.join("sweep.csv"), csv(&table)).context("writing sweep.csv")?;
    write_parquet(&dir.join("sweep.parquet"), &table)?;
    let plots = write_plots(dir, &table)?;
    if ctx.json {
        return ctx.print_json(&table);
    }
    let failed = table.rows.iter().filter(|r| r.error.is_some()).count();
    println!(
        "{} points, {} figures of merit{}: {}/sweep.csv, sweep.parquet and {} plots",
        table.rows.len(),
        table.collect.len(),
        if failed > 0 {
            format!(" ({failed} points failed: their `error` column says why)")
        } else {
            String::new()
        },
        dir.display(),
        plots
    );
    let mut errors: Vec<&str> = table.rows.iter().filter_map(|r| r.error.as_deref()).collect();
    errors.sort_unstable();
    errors.dedup();
    for e in errors.iter().take(3) {
        println!("  e.g. {e}");
    }
    Ok(())
}

/// A varied key's column: integers, numbers, booleans or text, as its values are.
enum Column {
    Int(Vec<i64>),
    Float(Vec<f64>),
    Bool(Vec<bool>),
    Text(Vec<String>),
}

fn key_column(t: &Table, k: usize) -> Column {
    let vals: Vec<&toml::Value> = t.rows.iter().map(|r| &r.point.values[k].1).collect();
    if vals.iter().all(|v| v.is_integer()) {
        Column::Int(vals.iter().filter_map(|v| v.as_integer()).collect())
    } else if vals.iter().all(|v| v.is_integer() || v.is_float()) {
        Column::Float(
            vals.iter()
                .map(|v| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap_or(f64::NAN))
                .collect(),
        )
    } else if vals.iter().all(|v| v.is_bool()) {
        Column::Bool(vals.iter().filter_map(|v| v.as_bool()).collect())
    } else {
        Column::Text(
            vals.iter().map(|v| v.as_str().map_or_else(|| v.to_string(), str::to_string)).collect(),
        )
    }
}

fn text_of(v: &toml::Value) -> String {
    v.as_str().map_or_else(|| v.to_string(), str::to_string)
}

fn field(s: &str) -> String {
    if s.contains([',', '"', '\n', '\r']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// `sweep.csv`: `point`, the keys, the figures of merit (empty where a point has none), `error`.
fn csv(t: &Table) -> String {
    let mut out = String::from("point");
    for name in t.keys.iter().chain(&t.collect) {
        let _ = write!(out, ",{}", field(name));
    }
    out.push_str(",error\n");
    for r in &t.rows {
        let _ = write!(out, "{}", r.point.index);
        for (_, v) in &r.point.values {
            let _ = write!(out, ",{}", field(&text_of(v)));
        }
        for v in &r.values {
            match v {
                Some(x) => {
                    let _ = write!(out, ",{x}");
                }
                None => out.push(','),
            }
        }
        let _ = writeln!(out, ",{}", field(r.error.as_deref().unwrap_or("")));
    }
    out
}

/// `sweep.parquet`: the same columns, typed (the keys as their values are, the figures of merit
/// as nullable doubles, `error` as nullable text), one row group, uncompressed.
fn write_parquet(path: &Path, t: &Table) -> Result<()> {
    let prim = |name: &str, ty: Physical, rep: Repetition, utf8: bool| -> Result<Arc<Type>> {
        let mut b = Type::primitive_type_builder(name, ty).with_repetition(rep);
        if utf8 {
            b = b.with_converted_type(ConvertedType::UTF8);
        }
        Ok(Arc::new(b.build()?))
    };
    let keys: Vec<Column> = (0..t.keys.len()).map(|k| key_column(t, k)).collect();
    let mut fields = vec![prim("point", Physical::INT64, Repetition::REQUIRED, false)?];
    for (name, c) in t.keys.iter().zip(&keys) {
        let (ty, utf8) = match c {
            Column::Int(_) => (Physical::INT64, false),
            Column::Float(_) => (Physical::DOUBLE, false),
            Column::Bool(_) => (Physical::BOOLEAN, false),
            Column::Text(_) => (Physical::BYTE_ARRAY, true),
        };
        fields.push(prim(name, ty, Repetition::REQUIRED, utf8)?);
    }
    for name in &t.collect {
        fields.push(prim(name, Physical::DOUBLE, Repetition::OPTIONAL, false)?);
    }
    fields.push(prim("error", Physical::BYTE_ARRAY, Repetition::OPTIONAL, true)?);
    let schema = Arc::new(Type::group_type_builder("sweep").with_fields(fields).build()?);
    let file =
        std::fs::File::create(path).with_context(|| format!("creating {}", path.display()))?;
    let mut writer =
        SerializedFileWriter::new(file, schema, Arc::new(WriterProperties::builder().build()))?;
    let mut group = writer.next_row_group()?;
    let index: Vec<i64> = t.rows.iter().map(|r| r.point.index as i64).collect();
    let mut column = 0usize;
    while let Some(mut col) = group.next_column()? {
        let (n_keys, n_fom) = (t.keys.len(), t.collect.len());
        match column {
            0 => {
                col.typed::<Int64Type>().write_batch(&index, None, None)?;
            }
            c if c <= n_keys => match &keys[c - 1] {
                Column::Int(v) => {
                    col.typed::<Int64Type>().write_batch(v, None, None)?;
                }
                Column::Float(v) => {
                    col.typed::<DoubleType>().write_batch(v, None, None)?;
                }
                Column::Bool(v) => {
                    col.typed::<BoolType>().write_batch(v, None, None)?;
                }
                Column::Text(v) => {
                    let b: Vec<ByteArray> = v.iter().map(|s| ByteArray::from(s.as_str())).collect();
                    col.typed::<ByteArrayType>().write_batch(&b, None, None)?;
                }
            },
            c if c <= n_keys + n_fom => {
                let f = c - 1 - n_keys;
                let present: Vec<f64> = t.rows.iter().filter_map(|r| r.values[f]).collect();
                let levels: Vec<i16> =
                    t.rows.iter().map(|r| i16::from(r.values[f].is_some())).collect();
                col.typed::<DoubleType>().write_batch(&present, Some(&levels), None)?;
            }
            _ => {
                let present: Vec<ByteArray> =
                    t.rows.iter().filter_map(|r| r.error.as_deref().map(ByteArray::from)).collect();
                let levels: Vec<i16> =
                    t.rows.iter().map(|r| i16::from(r.error.is_some())).collect();
                col.typed::<ByteArrayType>().write_batch(&present, Some(&levels), None)?;
            }
        }
        col.close()?;
        column += 1;
    }
    group.close()?;
    writer.close()?;
    Ok(())
}

/// The file-name part of a figure of merit: `mission.sizing.system_mass_kg` -> `mission_sizing_system_mass_kg`.
fn stem(name: &str) -> String {
    name.chars().map(|c| if c.is_ascii_alphanumeric() { c } else { '_' }).collect()
}

/// One trade plot per figure of merit (at most [`MAX_PLOTS`]): against the first numeric key,
/// a series per value of the next key when it has a few (a grid), else one scatter. Returns how
/// many were drawn.
fn write_plots(dir: &Path, t: &Table) -> Result<usize> {
    let numeric = |k: usize| {
        t.rows.iter().all(|r| r.point.values[k].1.is_integer() || r.point.values[k].1.is_float())
    };
    let Some(x) = (0..t.keys.len()).find(|&k| numeric(k)) else { return Ok(0) };
    let num =
        |v: &toml::Value| v.as_float().or(v.as_integer().map(|i| i as f64)).unwrap_or(f64::NAN);
    let group = (0..t.keys.len()).find(|&k| k != x).filter(|&k| {
        let mut seen: Vec<String> = t.rows.iter().map(|r| text_of(&r.point.values[k].1)).collect();
        seen.sort();
        seen.dedup();
        seen.len() <= 8
    });
    let mut drawn = 0;
    for (f, name) in t.collect.iter().enumerate().take(MAX_PLOTS) {
        let mut chart =
            Chart::new(format!("Trade study: {name}"), t.keys[x].as_str(), name.as_str());
        let mut series: Vec<(String, Vec<(f64, f64)>)> = Vec::new();
        for r in &t.rows {
            let Some(y) = r.values[f] else { continue };
            let label = group.map_or_else(
                || "points".to_string(),
                |g| format!("{} = {}", t.keys[g], text_of(&r.point.values[g].1)),
            );
            let p = (num(&r.point.values[x].1), y);
            match series.iter_mut().find(|(l, _)| *l == label) {
                Some((_, v)) => v.push(p),
                None => series.push((label, vec![p])),
            }
        }
        if series.is_empty() {
            continue;
        }
        for (label, mut pts) in series {
            pts.sort_by(|a, b| a.0.total_cmp(&b.0));
            chart =
                if group.is_some() { chart.line(label, &pts) } else { chart.points(label, &pts) };
        }
        chart
            .note(format!("{} points; y: {}", t.rows.len(), sig_range(t, f)))
            .save(&dir.join(format!("sweep_{}.png", stem(name))))?;
        drawn += 1;
    }
    Ok(drawn)
}

fn sig_range(t: &Table, f: usize) -> String {
    let v: Vec<f64> = t.rows.iter().filter_map(|r| r.values[f]).collect();
    let (lo, hi) =
        v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| (a.min(x), b.max(x)));
    format!("{} to {}", sig(lo, 4), sig(hi, 4))
}
