//! Plain JS arrays built from Rust slices in one call each: the numbers
//! cross the boundary as a typed-array view of wasm memory, and a small JS
//! loop copies them into an `Array`. A generic serde serialisation costs a
//! boundary call per element instead; for a 1000-speed power curve this is
//! the difference between about 10 µs and 0.4 ms.
//!
//! Missing values travel as NaN and come out as `null`. Rust code never
//! returns a NaN for a present value (every output is checked finite), so
//! the encoding is unambiguous.

use serde::Serialize;
use wasm_bindgen::prelude::*;

#[wasm_bindgen(inline_js = r#"
export function nullableArray(a) {
  const n = a.length, r = new Array(n);
  for (let i = 0; i < n; i++) { const x = a[i]; r[i] = x === x ? x : null; }
  return r;
}
export function boolArray(a) {
  const n = a.length, r = new Array(n);
  for (let i = 0; i < n; i++) r[i] = a[i] !== 0;
  return r;
}
"#)]
extern "C" {
    #[wasm_bindgen(js_name = nullableArray)]
    fn nullable_array(values: &[f64]) -> JsValue;
    #[wasm_bindgen(js_name = boolArray)]
    fn bool_array(values: &[u8]) -> JsValue;
}

/// A JS array of numbers or nulls, serialised as itself by
/// serde-wasm-bindgen (`#[serde(with = "serde_wasm_bindgen::preserve")]`
/// on the field holding it).
pub(super) struct JsArray(pub(super) JsValue);

impl Serialize for JsArray {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        serde_wasm_bindgen::preserve::serialize(&self.0, s)
    }
}

/// `values` as a JS array, `None` as `null`.
pub(super) fn nullable(values: &[Option<f64>]) -> JsArray {
    let raw: Vec<f64> = values.iter().map(|v| v.unwrap_or(f64::NAN)).collect();
    JsArray(nullable_array(&raw))
}

/// `values` as a JS array of numbers (all present).
pub(super) fn numbers(values: &[f64]) -> JsArray {
    JsArray(nullable_array(values))
}

/// `values` as a JS array of booleans.
pub(super) fn booleans(values: &[bool]) -> JsArray {
    let raw: Vec<u8> = values.iter().map(|&b| u8::from(b)).collect();
    JsArray(bool_array(&raw))
}
