//! `Engine`: fuzzy_core's general Takagi-Sugeno engine (fuzzylite 8 semantics) for
//! Python, with FLL / FIS import and export and code export. Conversion only: parsing,
//! evaluation and code generation are fuzzy_core's (`format`, `engine`, `codegen`).

use std::path::{Path, PathBuf};

use fuzzy_core::codegen::{to_c, to_rust, FloatType};
use fuzzy_core::engine::{paper_engine_with_table, Engine, Scratch};
use fuzzy_core::format::{from_fis, from_fll, to_fis, to_fll};
use numpy::ndarray::{ArrayD, IxDyn};
use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyString, PyType};

use crate::errors::{engine_err, input_err, type_err};
use crate::travel::{reduce, Reduced};

/// A Takagi-Sugeno engine with fuzzylite 8's semantics: up to 8 inputs with any of
/// fuzzylite's 17 input terms, several outputs with Constant and Linear terms, rules with
/// and/or, hedges and weights, every fuzzylite T-norm and S-norm, WeightedAverage and
/// WeightedSum, range locking and defaults. Read it from fuzzylite's FLL or MATLAB's
/// FIS (`from_fll`, `from_fis`, `load_fll`, `load_fis`), write it back (`to_fll`,
/// `to_fis`), evaluate it (`evaluate`, `process`) or export it as code (`export_rust`,
/// `export_c`). An output is NaN when no rule fired and it has no default.
#[pyclass(frozen, module = "pyfuzzy", name = "Engine")]
pub struct PyEngine {
    inner: Engine,
}

fn write(path: &Path, text: &str) -> PyResult<()> {
    std::fs::write(path, text)
        .map_err(|e| input_err(format!("cannot write {}: {e}", path.display())))
}

fn read(path: &Path) -> PyResult<String> {
    std::fs::read_to_string(path)
        .map_err(|e| input_err(format!("cannot read {}: {e}", path.display())))
}

/// A float64 array from `x` (NaN allowed: the engine gives it fuzzylite's meaning).
fn input_array<'py>(x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    if let Ok(a) = x.cast::<PyArrayDyn<f64>>() {
        return Ok(a.clone());
    }
    if let Ok(a) = x.cast::<numpy::PyUntypedArray>() {
        return Err(type_err(format!(
            "`x` must have dtype float64, got {} (convert with .astype(numpy.float64))",
            a.dtype()
        )));
    }
    let np = x.py().import("numpy")?;
    np.getattr("asarray")?
        .call1((x, np.getattr("float64")?))
        .map_err(|e| type_err(format!("`x` must be a float64 array-like ({e})")))?
        .cast_into::<PyArrayDyn<f64>>()
        .map_err(|_| type_err("`x`: numpy did not return a float64 array"))
}

#[pymethods]
impl PyEngine {
    /// Engine.from_fll(text): the engine described by FuzzyLite Language text.
    #[staticmethod]
    fn from_fll(text: &str) -> PyResult<Self> {
        Ok(PyEngine {
            inner: from_fll(text).map_err(|e| engine_err(e, None))?,
        })
    }

    /// Engine.from_fis(text): the engine described by MATLAB .fis text (Sugeno).
    #[staticmethod]
    fn from_fis(text: &str) -> PyResult<Self> {
        Ok(PyEngine {
            inner: from_fis(text).map_err(|e| engine_err(e, None))?,
        })
    }

    /// Engine.paper(E, Dm, Df, table=None): the paper's rule base (paper_fis) as a general
    /// engine; `table` (shape (5, 6)) replaces Table 2's consequents (a fitted table, say).
    #[staticmethod]
    #[allow(non_snake_case)]
    #[pyo3(signature = (E, Dm, Df, table = None))]
    fn paper(
        #[pyo3(from_py_with = crate::convert::real::E)] E: f64,
        #[pyo3(from_py_with = crate::convert::real::Dm)] Dm: f64,
        #[pyo3(from_py_with = crate::convert::real::Df)] Df: f64,
        table: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let t = match table.filter(|t| !t.is_none()) {
            None => fuzzy_core::paper::TABLE_2,
            Some(t) => crate::fis::paper::table_5x6(t)?,
        };
        Ok(PyEngine {
            inner: paper_engine_with_table(E, Dm, Df, &t).map_err(|e| engine_err(e, None))?,
        })
    }

    /// The engine as FLL text (reads back to the same engine, bit for bit).
    fn to_fll(&self) -> String {
        to_fll(&self.inner)
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyEngine>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
    }

    #[classattr]
    const __hash__: Option<Py<PyAny>> = None;

    /// Pickling: the engine's FLL text (its own exchange format, read back equal).
    fn __reduce__<'py>(slf: &Bound<'py, Self>) -> PyResult<Reduced<'py>> {
        let text = to_fll(&slf.get().inner);
        reduce(slf.as_any(), PyString::new(slf.py(), &text).into_any())
    }

    #[classmethod]
    fn _from_state(cls: &Bound<'_, PyType>, state: &str) -> PyResult<Self> {
        let _ = cls;
        Self::from_fll(state)
    }

    /// The engine as MATLAB .fis text; FuzzyError (kind 'Unsupported') naming the first
    /// feature FIS cannot express.
    fn to_fis(&self) -> PyResult<String> {
        to_fis(&self.inner).map_err(|e| engine_err(e, None))
    }

    /// The engine's name.
    #[getter]
    fn name(&self) -> String {
        self.inner.name().to_string()
    }

    /// Input names, in the order of the last axis of `evaluate`'s argument.
    #[getter]
    fn input_names(&self) -> Vec<String> {
        self.inner.inputs().iter().map(|v| v.name.clone()).collect()
    }

    /// Output names, in the order of the last axis of `evaluate`'s result.
    #[getter]
    fn output_names(&self) -> Vec<String> {
        self.inner
            .outputs()
            .iter()
            .map(|v| v.name.clone())
            .collect()
    }

    /// evaluate(x): x of shape (..., n_inputs) gives (..., n_outputs). NaN inputs are
    /// allowed (as in fuzzylite, they usually make the output its default or NaN).
    fn evaluate<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let arr = input_array(x)?;
        let ro = arr
            .try_readonly()
            .map_err(|e| input_err(format!("`x`: cannot borrow the array ({e})")))?;
        let view = ro.as_array();
        let shape = view.shape().to_vec();
        let (n, m) = (self.inner.inputs().len(), self.inner.outputs().len());
        if shape.last() != Some(&n) {
            return Err(input_err(format!(
                "`x` must have shape (..., {n}) (one value per input: {}), got {shape:?}",
                self.input_names().join(", ")
            )));
        }
        let flat: Vec<f64> = view.iter().copied().collect();
        let engine = &self.inner;
        let out = py.detach(|| {
            let mut out = vec![0.0; flat.len() / n * m];
            let mut s = Scratch::default();
            for (xi, yi) in flat.chunks_exact(n).zip(out.chunks_exact_mut(m)) {
                engine
                    .evaluate_with(xi, yi, &mut s)
                    .expect("lengths checked");
            }
            out
        });
        let mut oshape = shape;
        *oshape.last_mut().expect("non-empty") = m;
        let a = ArrayD::from_shape_vec(IxDyn(&oshape), out)
            .map_err(|e| input_err(format!("internal shape error: {e}")))?;
        Ok(numpy::PyArray::from_owned_array(py, a).into_any())
    }

    /// process({"input": value, ...}) -> {"output": value or None}: one point by name;
    /// None where no rule fired and the output has no default. Every input must be given.
    fn process<'py>(
        &self,
        py: Python<'py>,
        inputs: &Bound<'py, PyDict>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let mut x = vec![f64::NAN; self.inner.inputs().len()];
        let mut given = vec![false; x.len()];
        for (k, v) in inputs.iter() {
            let name: String = k
                .extract()
                .map_err(|_| type_err("`inputs` keys must be input names (str)"))?;
            let Some(i) = self.inner.input_index(&name) else {
                return Err(input_err(format!(
                    "unknown input '{name}' (inputs: {})",
                    self.input_names().join(", ")
                )));
            };
            x[i] = v
                .extract()
                .map_err(|_| type_err(format!("input '{name}' must be a float")))?;
            given[i] = true;
        }
        if let Some(i) = given.iter().position(|g| !g) {
            return Err(input_err(format!(
                "missing input '{}'",
                self.inner.inputs()[i].name
            )));
        }
        let y = self.inner.evaluate(&x).map_err(|e| engine_err(e, None))?;
        let d = PyDict::new(py);
        for (o, v) in self.inner.outputs().iter().zip(y) {
            d.set_item(&o.name, if v.is_nan() { None } else { Some(v) })?;
        }
        Ok(d)
    }

    /// export_rust(path, float="f64"): writes a self-contained no_std, no-heap Rust module
    /// with `pub fn evaluate(x: [F; N]) -> [F; M]` (f64: bit-identical to `evaluate`).
    #[pyo3(signature = (path, float = "f64"))]
    fn export_rust(&self, path: PathBuf, float: &str) -> PyResult<()> {
        let f: FloatType = float
            .parse()
            .map_err(|_| input_err(format!("`float` must be 'f64' or 'f32', got '{float}'")))?;
        write(&path, &to_rust(&self.inner, f))
    }

    /// export_c(path): writes C99 source `path` (e.g. "engine.c") and its header next to
    /// it ("engine.h") with `void <name>_evaluate(const double x[N], double y[M])`.
    /// Returns the header's path. Link with -lm.
    fn export_c(&self, path: PathBuf) -> PyResult<PathBuf> {
        let stem = path
            .file_stem()
            .and_then(|s| s.to_str())
            .ok_or_else(|| input_err(format!("`path` needs a file name: {}", path.display())))?
            .to_string();
        let (h, c) = to_c(&self.inner, &stem);
        let header = path.with_extension("h");
        write(&header, &h)?;
        write(&path, &c)?;
        Ok(header)
    }

    fn __repr__(&self) -> String {
        format!(
            "Engine(name={:?}, inputs={:?}, outputs={:?}, rules={})",
            self.inner.name(),
            self.input_names(),
            self.output_names(),
            self.inner
                .blocks()
                .iter()
                .map(|b| b.rules.len())
                .sum::<usize>()
        )
    }
}

/// load_fll(path): the engine of an FLL file (errors name the file and the line).
#[pyfunction]
fn load_fll(path: PathBuf) -> PyResult<PyEngine> {
    let text = read(&path)?;
    Ok(PyEngine {
        inner: from_fll(&text).map_err(|e| engine_err(e, Some(&path)))?,
    })
}

/// load_fis(path): the engine of a MATLAB .fis file (errors name the file and the line).
#[pyfunction]
fn load_fis(path: PathBuf) -> PyResult<PyEngine> {
    let text = read(&path)?;
    Ok(PyEngine {
        inner: from_fis(&text).map_err(|e| engine_err(e, Some(&path)))?,
    })
}

/// Adds `Engine`, `load_fll`, `load_fis` to the module.
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<PyEngine>()?;
    m.add_function(wrap_pyfunction!(load_fll, m)?)?;
    m.add_function(wrap_pyfunction!(load_fis, m)?)?;
    Ok(())
}
