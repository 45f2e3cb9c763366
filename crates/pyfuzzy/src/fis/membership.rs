//! `Membership` and its six subclasses (one per fuzzy_core shape), and the
//! conversions of lists of them.

use fuzzy_core::Membership;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyList, PyTuple};

use crate::convert::{map_elementwise, type_name};
use crate::errors::{fuzzy_err, type_err};

/// A membership function (fuzzy set) over one input, in the input's unit.
///
/// Build one with a subclass (`Triangle(a, b, c)`, `Trapezoid(a, b, c, d)`,
/// `LeftShoulder(a, b)`, `RightShoulder(a, b)`, `Singleton(x)`, `Gaussian(mean, sigma)`)
/// or the static factories of this class (`Membership.triangle(a, b, c)`, ...).
/// Calling it, `mf(x)`, gives the degree of membership in [0, 1] (float or array).
/// A vertical edge at 0 reads the sign of zero: `-0.0` is the left limit, `+0.0` the
/// right one (how the paper's CL/CR sets keep the obstacle's side at zero clearance).
#[pyclass(subclass, frozen, module = "pyfuzzy", name = "Membership")]
pub struct PyMembership {
    pub inner: Membership<f64>,
}

macro_rules! membership_subclass {
    ($rust:ident, $py:literal, $doc:literal) => {
        #[doc = $doc]
        #[pyclass(extends = PyMembership, frozen, module = "pyfuzzy", name = $py)]
        pub struct $rust;
    };
}

membership_subclass!(
    PyTriangle,
    "Triangle",
    "Triangle with feet a, c and peak b (a <= b <= c, a < c)."
);
membership_subclass!(
    PyTrapezoid,
    "Trapezoid",
    "Trapezoid rising on (a, b), 1 on [b, c], falling on (c, d)."
);
membership_subclass!(
    PyLeftShoulder,
    "LeftShoulder",
    "Left shoulder: 1 for x <= a, falling to 0 at b."
);
membership_subclass!(
    PyRightShoulder,
    "RightShoulder",
    "Right shoulder: 0 for x <= a, rising to 1 at b."
);
membership_subclass!(
    PySingleton,
    "Singleton",
    "Crisp singleton: 1 iff input == x."
);
membership_subclass!(
    PyGaussian,
    "Gaussian",
    "Gaussian exp(-((x - mean)/sigma)^2 / 2), sigma > 0."
);

/// A Python object of the right subclass for `m`.
pub fn membership_object(py: Python<'_>, m: Membership<f64>) -> PyResult<Py<PyAny>> {
    let base = PyClassInitializer::from(PyMembership { inner: m });
    Ok(match m {
        Membership::Triangle { .. } => Py::new(py, base.add_subclass(PyTriangle))?.into_any(),
        Membership::Trapezoid { .. } => Py::new(py, base.add_subclass(PyTrapezoid))?.into_any(),
        Membership::LeftShoulder { .. } => {
            Py::new(py, base.add_subclass(PyLeftShoulder))?.into_any()
        }
        Membership::RightShoulder { .. } => {
            Py::new(py, base.add_subclass(PyRightShoulder))?.into_any()
        }
        Membership::Singleton { .. } => Py::new(py, base.add_subclass(PySingleton))?.into_any(),
        Membership::Gaussian { .. } => Py::new(py, base.add_subclass(PyGaussian))?.into_any(),
    })
}

fn mf(
    r: Result<Membership<f64>, fuzzy_core::FuzzyError>,
) -> PyResult<PyClassInitializer<PyMembership>> {
    Ok(PyClassInitializer::from(PyMembership {
        inner: r.map_err(fuzzy_err)?,
    }))
}

fn kind_and_params(m: &Membership<f64>) -> (&'static str, Vec<(&'static str, f64)>) {
    match *m {
        Membership::Triangle { a, b, c } => ("triangle", vec![("a", a), ("b", b), ("c", c)]),
        Membership::Trapezoid { a, b, c, d } => {
            ("trapezoid", vec![("a", a), ("b", b), ("c", c), ("d", d)])
        }
        Membership::LeftShoulder { a, b } => ("left_shoulder", vec![("a", a), ("b", b)]),
        Membership::RightShoulder { a, b } => ("right_shoulder", vec![("a", a), ("b", b)]),
        Membership::Singleton { x } => ("singleton", vec![("x", x)]),
        Membership::Gaussian { mean, sigma } => {
            ("gaussian", vec![("mean", mean), ("sigma", sigma)])
        }
    }
}

#[pymethods]
impl PyMembership {
    /// Triangle (a, b, c): feet a, c, peak b.
    #[staticmethod]
    fn triangle(
        py: Python<'_>,
        #[pyo3(from_py_with = crate::convert::real::a)] a: f64,
        #[pyo3(from_py_with = crate::convert::real::b)] b: f64,
        #[pyo3(from_py_with = crate::convert::real::c)] c: f64,
    ) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::triangle(a, b, c).map_err(fuzzy_err)?)
    }

    /// Trapezoid (a, b, c, d).
    #[staticmethod]
    fn trapezoid(
        py: Python<'_>,
        #[pyo3(from_py_with = crate::convert::real::a)] a: f64,
        #[pyo3(from_py_with = crate::convert::real::b)] b: f64,
        #[pyo3(from_py_with = crate::convert::real::c)] c: f64,
        #[pyo3(from_py_with = crate::convert::real::d)] d: f64,
    ) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::trapezoid(a, b, c, d).map_err(fuzzy_err)?)
    }

    /// Left shoulder: 1 up to a, 0 from b on.
    #[staticmethod]
    fn left_shoulder(
        py: Python<'_>,
        #[pyo3(from_py_with = crate::convert::real::a)] a: f64,
        #[pyo3(from_py_with = crate::convert::real::b)] b: f64,
    ) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::left_shoulder(a, b).map_err(fuzzy_err)?)
    }

    /// Right shoulder: 0 up to a, 1 from b on.
    #[staticmethod]
    fn right_shoulder(
        py: Python<'_>,
        #[pyo3(from_py_with = crate::convert::real::a)] a: f64,
        #[pyo3(from_py_with = crate::convert::real::b)] b: f64,
    ) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::right_shoulder(a, b).map_err(fuzzy_err)?)
    }

    /// Singleton at x.
    #[staticmethod]
    fn singleton(
        py: Python<'_>,
        #[pyo3(from_py_with = crate::convert::real::x)] x: f64,
    ) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::singleton(x).map_err(fuzzy_err)?)
    }

    /// Gaussian with mean and standard deviation sigma > 0.
    #[staticmethod]
    fn gaussian(
        py: Python<'_>,
        #[pyo3(from_py_with = crate::convert::real::mean)] mean: f64,
        #[pyo3(from_py_with = crate::convert::real::sigma)] sigma: f64,
    ) -> PyResult<Py<PyAny>> {
        membership_object(py, Membership::gaussian(mean, sigma).map_err(fuzzy_err)?)
    }

    /// Degree of membership of x (float or float64 array, any shape), in [0, 1].
    fn __call__<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        let m = self.inner;
        if let Ok(f) = x.cast::<PyFloat>() {
            let v = f.value();
            if v.is_finite() {
                return Ok(PyFloat::new(py, m.eval(v)).into_any());
            }
        }
        map_elementwise(py, ["x"], [x], |[v]| m.eval(v))
    }

    /// Same as calling the set: the degree of membership of x.
    fn evaluate<'py>(&self, py: Python<'py>, x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
        self.__call__(py, x)
    }

    /// The shape's name: 'triangle', 'trapezoid', 'left_shoulder', 'right_shoulder',
    /// 'singleton' or 'gaussian'.
    #[getter]
    fn kind(&self) -> &'static str {
        kind_and_params(&self.inner).0
    }

    /// The parameters as a dict, e.g. {'a': -1.0, 'b': 0.0, 'c': 1.0}.
    #[getter]
    fn params<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in kind_and_params(&self.inner).1 {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    /// (lo, hi): the closed interval outside which the membership is 0 (+-inf for
    /// unbounded sides).
    #[getter]
    fn support(&self) -> (f64, f64) {
        self.inner.support()
    }

    fn __eq__(&self, other: &Bound<'_, PyAny>) -> bool {
        other
            .cast::<PyMembership>()
            .map(|o| o.get().inner == self.inner)
            .unwrap_or(false)
    }

    fn __hash__(&self) -> u64 {
        let (k, p) = kind_and_params(&self.inner);
        let mut h: u64 = k.len() as u64;
        for (_, v) in p {
            h = h.wrapping_mul(1_000_003) ^ v.to_bits();
        }
        h
    }

    fn __repr__(&self) -> String {
        let (k, p) = kind_and_params(&self.inner);
        let name = match k {
            "triangle" => "Triangle",
            "trapezoid" => "Trapezoid",
            "left_shoulder" => "LeftShoulder",
            "right_shoulder" => "RightShoulder",
            "singleton" => "Singleton",
            _ => "Gaussian",
        };
        let args: Vec<String> = p.iter().map(|(k, v)| format!("{k}={v:?}")).collect();
        format!("{name}({})", args.join(", "))
    }

    fn __reduce__<'py>(
        &self,
        py: Python<'py>,
    ) -> PyResult<(Bound<'py, PyAny>, Bound<'py, PyTuple>)> {
        let (k, p) = kind_and_params(&self.inner);
        let f = py.get_type::<PyMembership>().getattr(k)?;
        let args: Vec<f64> = p.into_iter().map(|(_, v)| v).collect();
        Ok((f, PyTuple::new(py, args)?))
    }
}

#[pymethods]
impl PyTriangle {
    #[new]
    fn new(
        #[pyo3(from_py_with = crate::convert::real::a)] a: f64,
        #[pyo3(from_py_with = crate::convert::real::b)] b: f64,
        #[pyo3(from_py_with = crate::convert::real::c)] c: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::triangle(a, b, c))?.add_subclass(PyTriangle))
    }
}

#[pymethods]
impl PyTrapezoid {
    #[new]
    fn new(
        #[pyo3(from_py_with = crate::convert::real::a)] a: f64,
        #[pyo3(from_py_with = crate::convert::real::b)] b: f64,
        #[pyo3(from_py_with = crate::convert::real::c)] c: f64,
        #[pyo3(from_py_with = crate::convert::real::d)] d: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::trapezoid(a, b, c, d))?.add_subclass(PyTrapezoid))
    }
}

#[pymethods]
impl PyLeftShoulder {
    #[new]
    fn new(
        #[pyo3(from_py_with = crate::convert::real::a)] a: f64,
        #[pyo3(from_py_with = crate::convert::real::b)] b: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::left_shoulder(a, b))?.add_subclass(PyLeftShoulder))
    }
}

#[pymethods]
impl PyRightShoulder {
    #[new]
    fn new(
        #[pyo3(from_py_with = crate::convert::real::a)] a: f64,
        #[pyo3(from_py_with = crate::convert::real::b)] b: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::right_shoulder(a, b))?.add_subclass(PyRightShoulder))
    }
}

#[pymethods]
impl PySingleton {
    #[new]
    fn new(
        #[pyo3(from_py_with = crate::convert::real::x)] x: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::singleton(x))?.add_subclass(PySingleton))
    }
}

#[pymethods]
impl PyGaussian {
    #[new]
    fn new(
        #[pyo3(from_py_with = crate::convert::real::mean)] mean: f64,
        #[pyo3(from_py_with = crate::convert::real::sigma)] sigma: f64,
    ) -> PyResult<PyClassInitializer<Self>> {
        Ok(mf(Membership::gaussian(mean, sigma))?.add_subclass(PyGaussian))
    }
}

/// A list of `Membership` objects.
pub fn membership_list(name: &str, obj: &Bound<'_, PyAny>) -> PyResult<Vec<Membership<f64>>> {
    let mut out = Vec::new();
    let iter = obj.try_iter().map_err(|_| {
        type_err(format!(
            "`{name}` must be a list of Membership, got {}",
            type_name(obj)
        ))
    })?;
    for (i, item) in iter.enumerate() {
        let item = item?;
        let m = item.cast::<PyMembership>().map_err(|_| {
            type_err(format!(
                "`{name}[{i}]` must be a Membership (Triangle, Trapezoid, ...), got {}",
                type_name(&item)
            ))
        })?;
        out.push(m.get().inner);
    }
    Ok(out)
}

/// `sets` as a Python list of `Membership` objects of the right subclasses.
pub fn membership_pylist<'py>(
    py: Python<'py>,
    sets: &[Membership<f64>],
) -> PyResult<Bound<'py, PyList>> {
    let objs: PyResult<Vec<Py<PyAny>>> = sets.iter().map(|m| membership_object(py, *m)).collect();
    PyList::new(py, objs?)
}
