//! `p2mesh`: mesh a domain, renumber a mesh, or print a mesh's statistics, from the command line.
//!
//! Hand-written argument parsing: `--flag VALUE` or `--flag=VALUE`, each flag at most once,
//! unknown flags rejected. Results go to stdout (or `-o FILE`); errors go to stderr as
//! `p2mesh: error CODE: message` with exit code 2 for usage errors and 1 for everything else.

use p2mesh::{
    quality_stats, read_msh, write, write_triangle, Domain, Format, Mesh, Method, Metrics, Options,
    QualityStats, Renumbering,
};
use std::fmt::Write as _;
use std::process::ExitCode;

const HELP: &str = "\
p2mesh: graded quality 3-node and curved 6-node triangle meshes of 2D domains

Usage:
  p2mesh mesh DOMAIN.json [options]    mesh a domain (see `p2mesh mesh --help`)
  p2mesh renumber MESH.msh [options]   renumber a mesh's nodes for a small profile
  p2mesh stats FILE                    counts, quality and profile metrics of a mesh, as JSON
  p2mesh --help                        this text
  p2mesh --version                     the version

Each command takes --help. Errors are printed to stderr as `p2mesh: error CODE: message`;
the exit code is 2 for a usage error and 1 for any other error.
";

const MESH_HELP: &str = "\
p2mesh mesh DOMAIN.json [options]

Meshes the domain in DOMAIN.json (the p2mesh domain JSON) and writes the mesh.

Options:
  --order 1|2           3-node (1, default) or 6-node (2) elements, boundary mid-nodes on the
                        exact curves
  --min-angle DEG       minimum angle bound for refinement, 0..34 degrees (default 25;
                        0 disables refinement)
  --max-area A          upper bound on element area (default: none)
  --smooth N            smoothing sweeps, 0..1000 (default 3)
  --alpha A             the space test factor of the paper's eq. (3), 1..4 (default 1.414…)
  --max-nodes N         refuse (TOO_LARGE) a mesh of more nodes (default 10000000)
  --max-work N          stop (WORK_BUDGET) after N operations: walk steps, cavity triangles,
                        edge flips (default 1e10)
  --renumber METHOD     node renumbering: paper|rcm|sloan|none|best (default best: the smallest
                        total profile of paper, rcm and sloan)
  --format FORMAT       msh (Gmsh 4.1) | msh2 (Gmsh 2.2) | vtk | vtu | node (Triangle
                        .node/.ele/.poly) | json | svg; default from the -o extension, else json
  -o, --output FILE     output file (default: stdout; `-` is stdout). With --format node the
                        .ele and .poly files are written next to FILE
  -h, --help            this text
";

const RENUMBER_HELP: &str = "\
p2mesh renumber MESH.msh [options]

Reads a Gmsh MSH file (4.1 or 2.2, 3- or 6-node triangles), renumbers its nodes (and orders the
elements to match) and prints the method used and the profile metrics before and after as JSON
to stdout: {method, before, after, maxFront, rmsFront}, each metrics object holding
halfBandwidth, envelope, totalProfile, averageProfile, maxWavefront, rmsWavefront.

Options:
  --method METHOD       paper|rcm|sloan|best|none (default best; best keeps the smallest total
                        profile of paper, rcm and sloan; none only measures)
  --format FORMAT       format of the renumbered mesh: msh|msh2|vtk|vtu|node|json|svg;
                        default from the -o extension, else msh
  -o, --output FILE     write the renumbered mesh to FILE (`-` is not allowed: stdout holds
                        the metrics); without -o only the metrics are printed
  -h, --help            this text
";

const STATS_HELP: &str = "\
p2mesh stats FILE

Reads a Gmsh MSH file (4.1 or 2.2) and prints as JSON: node, element and boundary edge counts
(nodes, elements, order, boundaryEdges), the quality statistics (quality: Q of the
paper's eq. 5, angles in degrees, histograms, worst elements) and the profile metrics of the
file's node numbering (profile) and the frontal-solver front of its element order (front:
max, rms).

Options:
  -h, --help            this text
";

/// A failure to report: the stable code, the message, and whether it is a usage error.
struct Failure {
    code: String,
    message: String,
    usage: bool,
}

/// Errors of the library, from the input files or the meshing itself.
impl From<p2mesh::Error> for Failure {
    fn from(e: p2mesh::Error) -> Self {
        Failure { code: e.code().to_string(), message: e.to_string(), usage: false }
    }
}

/// A library error caused by the command line (a flag or its value).
fn usage_err(e: p2mesh::Error) -> Failure {
    Failure { usage: true, ..e.into() }
}

fn usage(code: &str, message: String) -> Failure {
    Failure { code: code.into(), message, usage: true }
}

fn io_failure(what: &str, path: &str, e: std::io::Error) -> Failure {
    Failure { code: "IO".into(), message: format!("cannot {what} {path}: {e}"), usage: false }
}

/// Parsed command arguments: positionals in order, flags with values, and `--help`.
struct Args {
    positional: Vec<String>,
    flags: Vec<(&'static str, String)>,
    help: bool,
}

impl Args {
    fn get(&self, name: &str) -> Option<&str> {
        self.flags.iter().find(|(n, _)| *n == name).map(|(_, v)| v.as_str())
    }
}

/// Parses `args` against `flags`: (canonical name, aliases), each taking one value.
fn parse(args: &[String], flags: &[(&'static str, &[&str])]) -> Result<Args, Failure> {
    let mut out = Args { positional: Vec::new(), flags: Vec::new(), help: false };
    let mut i = 0;
    while i < args.len() {
        let a = &args[i];
        i += 1;
        if a == "-h" || a == "--help" {
            out.help = true;
            continue;
        }
        if a.starts_with('-') && a != "-" {
            let (key, inline) = match a.split_once('=') {
                Some((k, v)) if k.starts_with("--") => (k, Some(v.to_string())),
                _ => (a.as_str(), None),
            };
            let Some(&(name, _)) = flags.iter().find(|(n, aliases)| *n == key || aliases.contains(&key))
            else {
                return Err(usage_err(p2mesh::Error::UnknownOption { key: key.to_string() }));
            };
            let value = match inline {
                Some(v) => v,
                None => {
                    let v = args
                        .get(i)
                        .cloned()
                        .ok_or_else(|| usage("BAD_OPTION", format!("option {key} needs a value")))?;
                    i += 1;
                    v
                }
            };
            if out.get(name).is_some() {
                return Err(usage("BAD_OPTION", format!("option {name} is given twice")));
            }
            out.flags.push((name, value));
        } else {
            out.positional.push(a.clone());
        }
    }
    Ok(out)
}

/// Exactly one positional argument, named `what` in the error.
fn one_input(args: &Args, what: &str) -> Result<String, Failure> {
    match args.positional.as_slice() {
        [one] => Ok(one.clone()),
        [] => Err(usage("BAD_OPTION", format!("missing {what}"))),
        [_, extra, ..] => Err(usage("BAD_OPTION", format!("unexpected argument \"{extra}\""))),
    }
}

fn bad_value(name: &str, message: &str) -> Failure {
    usage_err(p2mesh::Error::BadOption { name: name.into(), message: message.into() })
}

/// The output format: `--format`, else the `-o` extension, else `fallback`.
fn output_format(args: &Args, fallback: Format) -> Result<Format, Failure> {
    if let Some(f) = args.get("--format") {
        return f.parse::<Format>().map_err(usage_err);
    }
    let ext = args.get("--output").and_then(|o| std::path::Path::new(o).extension()).and_then(|e| e.to_str());
    Ok(match ext {
        Some("msh") => Format::Msh41,
        Some("vtk") => Format::Vtk,
        Some("vtu") => Format::Vtu,
        Some("node") => Format::TriangleNode,
        Some("json") => Format::Json,
        Some("svg") => Format::Svg,
        _ => fallback,
    })
}

fn read_text(path: &str) -> Result<String, Failure> {
    std::fs::read_to_string(path).map_err(|e| io_failure("read", path, e))
}

fn write_file(path: &str, text: &str) -> Result<(), Failure> {
    std::fs::write(path, text).map_err(|e| io_failure("write", path, e))
}

/// Writes `mesh` in `format` to `output` (`None` or `-`: stdout). Triangle files need a path.
fn emit(mesh: &Mesh, format: Format, output: Option<&str>) -> Result<(), Failure> {
    let output = output.filter(|&o| o != "-");
    if format == Format::TriangleNode {
        let Some(path) = output else {
            return Err(bad_value(
                "format",
                "node writes three files (.node, .ele, .poly): give -o FILE.node",
            ));
        };
        let (node, ele, poly) = write_triangle(mesh)?;
        let stem = path.strip_suffix(".node").unwrap_or(path);
        write_file(&format!("{stem}.node"), &node)?;
        write_file(&format!("{stem}.ele"), &ele)?;
        return write_file(&format!("{stem}.poly"), &poly);
    }
    let text = write(mesh, format)?;
    match output {
        Some(path) => write_file(path, &text),
        None => {
            print!("{text}");
            Ok(())
        }
    }
}

fn cmd_mesh(rest: &[String]) -> Result<(), Failure> {
    let args = parse(
        rest,
        &[
            ("--order", &[]),
            ("--min-angle", &[]),
            ("--max-area", &[]),
            ("--smooth", &[]),
            ("--alpha", &[]),
            ("--max-nodes", &[]),
            ("--max-work", &[]),
            ("--renumber", &[]),
            ("--format", &[]),
            ("--output", &["-o"]),
        ],
    )?;
    if args.help {
        print!("{MESH_HELP}");
        return Ok(());
    }
    let input = one_input(&args, "DOMAIN.json")?;
    let mut options = Options::default();
    match args.get("--order") {
        None => {}
        Some("1") => options = options.with_order(1),
        Some("2") => options = options.with_order(2),
        Some(_) => return Err(bad_value("order", "must be 1 or 2")),
    }
    if let Some(v) = args.get("--min-angle") {
        let deg = v.parse::<f64>().map_err(|_| bad_value("minAngle", "must be a number of degrees"))?;
        options = options.with_min_angle(deg);
    }
    if let Some(v) = args.get("--max-area") {
        let a = v.parse::<f64>().map_err(|_| bad_value("maxArea", "must be a positive number"))?;
        options = options.with_max_area(Some(a));
    }
    if let Some(v) = args.get("--smooth") {
        let n = v.parse::<u32>().map_err(|_| bad_value("smooth", "must be a whole number of sweeps"))?;
        options = options.with_smooth(n);
    }
    if let Some(v) = args.get("--alpha") {
        let a = v.parse::<f64>().map_err(|_| bad_value("alpha", "must be a number from 1 to 4"))?;
        options = options.with_alpha(a);
    }
    if let Some(v) = args.get("--max-nodes") {
        let n = v.parse::<u32>().map_err(|_| bad_value("maxNodes", "must be a whole number"))?;
        options = options.with_max_nodes(n);
    }
    if let Some(v) = args.get("--max-work") {
        // Accepts 1e10 as well as 10000000000; whole numbers only.
        let w = v.parse::<f64>().ok().filter(|w| w.fract() == 0.0 && *w >= 0.0 && *w <= u64::MAX as f64);
        let w = w.ok_or_else(|| bad_value("maxWork", "must be a whole number of operations"))?;
        options = options.with_max_work(w as u64);
    }
    if let Some(v) = args.get("--renumber") {
        let method = parse_method(v, "renumber")?;
        options = options.with_renumber(method.unwrap_or(Method::None));
    }
    options.check().map_err(usage_err)?;
    let format = output_format(&args, Format::Json)?;
    let domain = Domain::from_json(&read_text(&input)?)?;
    let mesh = p2mesh::mesh(&domain, &options)?;
    if !mesh.report.refinement_complete {
        eprintln!(
            "p2mesh: warning: the node budget ran out before every element met the angle bound \
             ({} elements left worse)",
            mesh.report.unresolved.len()
        );
    }
    emit(&mesh, format, args.get("--output"))
}

fn cmd_renumber(rest: &[String]) -> Result<(), Failure> {
    let args = parse(rest, &[("--method", &[]), ("--format", &[]), ("--output", &["-o"])])?;
    if args.help {
        print!("{RENUMBER_HELP}");
        return Ok(());
    }
    let input = one_input(&args, "MESH.msh")?;
    let method = parse_method(args.get("--method").unwrap_or("best"), "method")?;
    let format = output_format(&args, Format::Msh41)?;
    if args.get("--output") == Some("-") {
        return Err(bad_value("output", "stdout holds the metrics: give a file name"));
    }
    let mesh = read_msh(&read_text(&input)?)?;
    let (renumbered, report) = p2mesh::renumber(&mesh, method.unwrap_or(Method::None))?;
    if let Some(path) = args.get("--output") {
        emit(&renumbered, format, Some(path))?;
    }
    println!("{}", renumbering_json(&report));
    Ok(())
}

fn cmd_stats(rest: &[String]) -> Result<(), Failure> {
    let args = parse(rest, &[])?;
    if args.help {
        print!("{STATS_HELP}");
        return Ok(());
    }
    let input = one_input(&args, "FILE")?;
    let mesh = read_msh(&read_text(&input)?)?;
    let stats: QualityStats = quality_stats(&mesh);
    let quality = serde_json::to_string(&stats).map_err(|e| Failure {
        code: "INTERNAL".into(),
        message: e.to_string(),
        usage: false,
    })?;
    let mut out = String::new();
    let _ = write!(
        out,
        "{{\"nodes\":{},\"elements\":{},\"order\":{},\"boundaryEdges\":{},\"quality\":{quality}",
        mesh.node_count(),
        mesh.element_count(),
        mesh.order,
        mesh.boundary_markers.len()
    );
    let _ = write!(out, ",\"profile\":{}", profile_json(&mesh)?);
    out.push('}');
    println!("{out}");
    Ok(())
}

/// A renumbering method from its name; `None` for `"none"`.
fn parse_method(s: &str, flag: &str) -> Result<Option<Method>, Failure> {
    match s.parse::<Method>() {
        Ok(Method::None) => Ok(None),
        Ok(m) => Ok(Some(m)),
        Err(_) => Err(bad_value(flag, "must be one of paper, rcm, sloan, none, best")),
    }
}

/// `x` as a JSON number (`null` when not finite), shortest round-trip digits.
fn num(x: f64) -> String {
    serde_json::to_string(&x).unwrap_or_else(|_| "null".into())
}

fn metrics_json(m: &Metrics) -> String {
    format!(
        "{{\"halfBandwidth\":{},\"envelope\":{},\"totalProfile\":{},\"averageProfile\":{},\"maxWavefront\":{},\"rmsWavefront\":{}}}",
        m.half_bandwidth,
        m.envelope,
        m.total_profile,
        num(m.average_profile),
        m.max_wavefront,
        num(m.rms_wavefront)
    )
}

fn renumbering_json(r: &Renumbering) -> String {
    format!(
        "{{\"method\":\"{}\",\"before\":{},\"after\":{},\"maxFront\":{},\"rmsFront\":{}}}",
        r.method.as_str(),
        metrics_json(&r.before),
        metrics_json(&r.after),
        r.max_front,
        num(r.rms_front)
    )
}

/// The profile metrics and element front of the mesh's own numbering.
fn profile_json(mesh: &Mesh) -> Result<String, Failure> {
    let (_, r) = p2mesh::renumber(mesh, Method::None)?;
    Ok(format!(
        "{},\"front\":{{\"max\":{},\"rms\":{}}}",
        metrics_json(&r.before),
        r.max_front,
        num(r.rms_front)
    ))
}

fn run(args: &[String]) -> Result<(), Failure> {
    match args.first().map(String::as_str) {
        None | Some("-h") | Some("--help") | Some("help") => {
            print!("{HELP}");
            Ok(())
        }
        Some("-V") | Some("--version") => {
            println!("p2mesh {}", env!("CARGO_PKG_VERSION"));
            Ok(())
        }
        Some("mesh") => cmd_mesh(&args[1..]),
        Some("renumber") => cmd_renumber(&args[1..]),
        Some("stats") => cmd_stats(&args[1..]),
        Some(other) if other.starts_with('-') => {
            Err(usage_err(p2mesh::Error::UnknownOption { key: other.into() }))
        }
        Some(other) => {
            Err(usage("BAD_OPTION", format!("unknown command \"{other}\" (mesh, renumber, stats)")))
        }
    }
}

fn main() -> ExitCode {
    let mut args = Vec::new();
    for a in std::env::args_os().skip(1) {
        match a.into_string() {
            Ok(s) => args.push(s),
            Err(a) => {
                eprintln!("p2mesh: error BAD_OPTION: argument {a:?} is not valid UTF-8");
                return ExitCode::from(2);
            }
        }
    }
    match run(&args) {
        Ok(()) => ExitCode::SUCCESS,
        Err(f) => {
            eprintln!("p2mesh: error {}: {}", f.code, f.message);
            if f.usage {
                eprintln!("run `p2mesh --help` for usage");
                ExitCode::from(2)
            } else {
                ExitCode::from(1)
            }
        }
    }
}
