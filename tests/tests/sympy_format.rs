//! `--format sympy`: for every built-in arm, the SymPy scripts of `kingen fk`, `kingen jacobian` and (with
//! inertial data) `kingen dynamics` are run by `python3`, their closed forms turned into functions by
//! `sympy.lambdify` and evaluated on 10,000 random inputs; every entry must equal kingen's numeric path. Skipped,
//! with a message, when python3, NumPy or SymPy is missing, unless `KINGEN_REQUIRE_PYTHON` is set (as CI does).

mod emitted;

use emitted::{close, doubles, flat_inputs, parameter_values, samples, Sample, SAMPLES};
use kingen::cli_emit::{dynamics_sympy, fk_sympy, jacobian_sympy};
use kingen::numeric::{self, JacobianFrame, NumRobot};
use kingen::robot::BUILTIN;
use kingen::sym::Name;
use std::cell::OnceCell;
use std::process::Command;

fn have_sympy() -> bool {
    let ok = Command::new("python3").args(["-c", "import numpy, sympy"]).output().is_ok_and(|o| o.status.success());
    if !ok {
        assert!(
            std::env::var_os("KINGEN_REQUIRE_PYTHON").is_none(),
            "KINGEN_REQUIRE_PYTHON is set but SymPy is missing"
        );
        println!("skipped: python3 with numpy and sympy is not installed (pip install numpy sympy)");
    }
    ok
}

/// The driver: lambdifies `closed_forms` over `inputs`, writes every entry's value per sample (binary doubles)
/// and prints the entries' names, one a line.
fn driver(dir: &str, n: usize, values: &[(Name, f64)], modules: &[&str]) -> String {
    let params: Vec<String> = values.iter().map(|(p, v)| format!("{:?}: {v:?}", p.as_str())).collect();
    format!(
        "import sys, importlib\nimport numpy as np\nimport sympy as sp\nsys.path.insert(0, {dir:?})\n\
         data = np.fromfile(sys.argv[1], dtype='<f8').reshape(-1, {width})\ncount = data.shape[0]\n\
         params = {{{params}}}\n\
         def column(s):\n\
         \x20   name = s.name\n\
         \x20   for prefix, offset in (('qdd', {qdd}), ('qd', {n}), ('q', 0)):\n\
         \x20       rest = name[len(prefix):]\n\
         \x20       if name.startswith(prefix) and rest.isdigit():\n\
         \x20           return data[:, offset + int(rest) - 1]\n\
         \x20   return np.full(count, params[name])\n\
         names, cols = [], []\n\
         for module in {modules:?}:\n\
         \x20   forms = importlib.import_module(module)\n\
         \x20   f = sp.lambdify(forms.inputs, list(forms.closed_forms.values()), 'numpy')\n\
         \x20   cols += f(*[column(s) for s in forms.inputs])\n\
         \x20   names += list(forms.closed_forms.keys())\n\
         out = np.stack([np.broadcast_to(np.asarray(c, dtype=float), (count,)) for c in cols], axis=1)\n\
         out.astype('<f8').tofile(sys.argv[2])\n\
         print('\\n'.join(names))\n",
        width = 4 * n + 16,
        params = params.join(", "),
        qdd = 2 * n,
    )
}

/// The numeric path's quantities at one sample, each computed the first time an entry asks.
struct References<'a> {
    num: &'a NumRobot,
    s: &'a Sample,
    fk: OnceCell<nalgebra::Matrix4<f64>>,
    jacobian: OnceCell<nalgebra::DMatrix<f64>>,
    mass: OnceCell<nalgebra::DMatrix<f64>>,
    coriolis: OnceCell<nalgebra::DVector<f64>>,
    gravity: OnceCell<nalgebra::DVector<f64>>,
}

impl References<'_> {
    /// The value of the entry `name` (`n_x`, `J23`, `M12`, `C1`, `G3`).
    fn get(&self, name: &str) -> f64 {
        let (num, s) = (self.num, self.s);
        if let Some((col, axis)) = name.split_once('_') {
            let j = ["n", "s", "a", "p"].iter().position(|c| *c == col).expect("a column");
            let i = ["x", "y", "z"].iter().position(|a| *a == axis).expect("an axis");
            return self.fk.get_or_init(|| numeric::fk(num, &s.q))[(i, j)];
        }
        let (head, index) = name.split_at(name.find(|c: char| c.is_ascii_digit()).expect("an index"));
        let ix: Vec<usize> = index.bytes().map(|b| usize::from(b - b'1')).collect();
        match head {
            "J" => self.jacobian.get_or_init(|| numeric::jacobian(num, &s.q, JacobianFrame::Base))[(ix[0], ix[1])],
            "M" => self.mass.get_or_init(|| numeric::mass_matrix(num, &s.q))[(ix[0], ix[1])],
            "C" => self.coriolis.get_or_init(|| numeric::coriolis_torques(num, &s.q, &s.qd))[ix[0]],
            "G" => self.gravity.get_or_init(|| numeric::gravity_torques(num, &s.q))[ix[0]],
            other => panic!("no numeric reference for `{other}`"),
        }
    }
}

/// Runs the scripts `(what, text)` of one arm in one python3 and checks every entry; returns how many.
fn check(robot: &str, scripts: &[(&str, String)], seed: u64) -> usize {
    let r = kingen::robot::load(robot).unwrap();
    let values = parameter_values(&r, seed);
    let num = r.numeric(&|n: Name| values.iter().find(|(k, _)| *k == n).map(|(_, v)| *v)).unwrap();
    let dir = std::env::temp_dir().join(format!("kingen-sympy-{}-{}", std::process::id(), r.name));
    std::fs::create_dir_all(&dir).unwrap();
    let modules: Vec<String> = scripts.iter().map(|(what, _)| format!("forms_{what}")).collect();
    for ((_, text), module) in scripts.iter().zip(&modules) {
        std::fs::write(dir.join(format!("{module}.py")), text).unwrap();
    }
    let modules: Vec<&str> = modules.iter().map(String::as_str).collect();
    std::fs::write(dir.join("driver.py"), driver(dir.to_str().unwrap(), r.dof(), &values, &modules)).unwrap();
    let what = modules.join(" ");
    let samples = samples(&num, seed, emitted::SAMPLES);
    std::fs::write(dir.join("in.bin"), flat_inputs(&samples)).unwrap();
    let out = Command::new("python3").current_dir(&dir).args(["driver.py", "in.bin", "out.bin"]).output().unwrap();
    assert!(out.status.success(), "{robot} {what}: python3 failed:\n{}", String::from_utf8_lossy(&out.stderr));
    let names: Vec<String> = String::from_utf8(out.stdout).unwrap().lines().map(String::from).collect();
    let got = doubles(&std::fs::read(dir.join("out.bin")).unwrap());
    assert_eq!(got.len(), names.len() * SAMPLES, "{robot} {what}");
    for (s, row) in samples.iter().zip(got.chunks_exact(names.len())) {
        let refs = References {
            num: &num,
            s,
            fk: OnceCell::new(),
            jacobian: OnceCell::new(),
            mass: OnceCell::new(),
            coriolis: OnceCell::new(),
            gravity: OnceCell::new(),
        };
        for (name, g) in names.iter().zip(row) {
            close(&format!("{robot} {what} {name} (sympy)"), *g, refs.get(name), 1e-10, s);
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    names.len()
}

/// An arm whose twists and offsets are constant angles that are not multiples of pi/2 (`0.3`, `pi/12`,
/// `0.3 + pi/4`, a 17-digit decimal): SymPy must be given their values, not symbols named after them.
const TWISTED: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/twisted.toml");
/// An arm at pi/4, pi/3, pi/6 and 3 pi/4, whose cosines and sines the algebra knows exactly (`sin(pi/4)` is
/// `cos(pi/4)`, `sin(pi/6)` is 1/2): what it writes for SymPy must keep those values.
const SPECIAL: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/data/special_angles.toml");

#[test]
fn every_builtin_arm_and_two_with_constant_angles_in_sympy_equals_the_numeric_path() {
    if !have_sympy() {
        return;
    }
    std::thread::scope(|scope| {
        let halves: Vec<_> = [0, 1]
            .map(|h| {
                scope.spawn(move || {
                    let arms = BUILTIN.iter().map(|(name, _)| *name).chain([TWISTED, SPECIAL]);
                    for (i, robot) in arms.enumerate().filter(|(i, _)| i % 2 == h) {
                        let seed = 200 + i as u64;
                        let mut scripts = vec![
                            ("fk", fk_sympy(robot, None).unwrap()),
                            ("jacobian", jacobian_sympy(robot, JacobianFrame::Base).unwrap()),
                        ];
                        match dynamics_sympy(robot, None) {
                            Ok(script) => scripts.push(("dynamics", script)),
                            Err(e) => assert!(e.contains("no inertial data"), "{e}"),
                        }
                        let entries = check(robot, &scripts, seed);
                        println!("{robot}: {entries} entries of {} scripts", scripts.len());
                    }
                })
            })
            .into_iter()
            .collect();
        for h in halves {
            h.join().unwrap();
        }
    });
}

#[test]
fn the_script_names_the_atoms_and_the_command_refuses_other_uses() {
    let s = fk_sympy("puma560", None).unwrap();
    assert!(
        s.contains("import sympy as sp") && s.contains("c23 = sp.cos(q2 + q3)") && s.contains("T = sp.Matrix("),
        "{s}"
    );
    let (code, out, _) = kingen_tests::run_kingen(&["jacobian", "planar2r", "--format", "sympy"]);
    assert_eq!(code, Some(0));
    assert!(out.contains("J = sp.Matrix("), "{out}");
    let (code, _, stderr) = kingen_tests::run_kingen(&["singularities", "planar2r", "--format", "sympy"]);
    assert_eq!(code, Some(2));
    assert!(stderr.contains("--format sympy: available on"), "{stderr}");
    assert!(dynamics_sympy("puma560-dyn", Some("speed")).unwrap_err().contains("expected mass"));
}
