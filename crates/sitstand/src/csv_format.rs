//! How sitstand writes tables: numbers as the shortest text that reads back to the same value
//! (empty for NaN or a missing value), rows through the `csv` crate. A leaf shared by every
//! module that writes or reads a CSV file, so that each file's schema can be one serde struct used
//! both ways (see [`cell`]).

/// Serialises rows with a header into CSV bytes.
pub fn csv_bytes(header: &[String], rows: impl IntoIterator<Item = Vec<String>>) -> Vec<u8> {
    let mut w = csv::Writer::from_writer(Vec::new());
    w.write_record(header)
        .expect("writing CSV to memory cannot fail");
    for r in rows {
        w.write_record(&r)
            .expect("writing CSV to memory cannot fail");
    }
    w.into_inner().expect("writing CSV to memory cannot fail")
}

/// Serialises typed rows into CSV bytes, the header being the row type's field names. With no
/// rows the header is still written (from `empty`, a row serialised only for its names).
pub fn csv_rows<T: serde::Serialize>(rows: &[T], empty: &T) -> Vec<u8> {
    let mut w = csv::Writer::from_writer(Vec::new());
    if rows.is_empty() {
        w.serialize(empty)
            .expect("writing CSV to memory cannot fail");
        let bytes = w.into_inner().expect("writing CSV to memory cannot fail");
        let end = bytes
            .iter()
            .position(|&b| b == b'\n')
            .map_or(bytes.len(), |i| i + 1);
        return bytes[..end].to_vec();
    }
    for r in rows {
        w.serialize(r).expect("writing CSV to memory cannot fail");
    }
    w.into_inner().expect("writing CSV to memory cannot fail")
}

/// A float as written to CSV: shortest round-trip representation; empty for NaN; a negative
/// zero is written `0` (it is the same number, and `-0` reads as a sign that is not there).
pub fn num(v: f64) -> String {
    if v == 0.0 {
        "0".into()
    } else if v.is_finite() {
        format!("{v}")
    } else {
        String::new()
    }
}

/// A value that stands for a decimal — a grid point (`min + i·step`), a frame time
/// (`duration · i / n`), a sum of configured lengths (seat height + hip above seat) — rounded to
/// 13 significant digits, so that it is written as that decimal (0.463, not 0.46299999999999997;
/// 0.03, not 0.030000000000000002). Rounding moves it by at most 5·10⁻¹⁴ of its size: only for
/// reporting, never fed back into a computation. A negative zero becomes zero.
pub fn decimal(v: f64) -> f64 {
    if !v.is_finite() || v == 0.0 {
        return if v == 0.0 { 0.0 } else { v };
    }
    format!("{v:.12e}").parse().unwrap_or(v)
}

/// [`num`] of [`decimal`]: a grid or configuration value as the decimal it stands for.
pub fn dec(v: f64) -> String {
    num(decimal(v))
}

/// A float for messages: the shortest round-trip text, in exponent form beyond 10¹⁵ or below
/// 10⁻⁶ in magnitude (`1e-30`, not `0.000…01`); `NaN`, `inf`, `-inf` as Rust writes them.
///
/// ```
/// use sitstand::csv_format::readable;
///
/// assert_eq!(readable(1e-30), "1e-30");
/// assert_eq!(readable(-1e308), "-1e308");
/// assert_eq!(readable(0.25), "0.25");
/// assert_eq!(readable(73.8), "73.8");
/// ```
pub fn readable(v: f64) -> String {
    let a = v.abs();
    if v.is_finite() && v != 0.0 && !(1e-6..1e15).contains(&a) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// serde adaptors for numeric cells written with [`num`]: use as
/// `#[serde(with = "crate::csv_format::cell")]` on `f64` fields and
/// `#[serde(with = "crate::csv_format::cell::optional", default)]` on `Option<f64>` fields.
pub mod cell {
    use serde::{Deserialize, Deserializer, Serializer};

    /// Writes `v` with [`super::num`].
    pub fn serialize<S: Serializer>(v: &f64, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&super::num(*v))
    }

    /// Reads a number; an empty cell is NaN.
    pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
        let text = String::deserialize(d)?;
        parse(&text).map(|v| v.unwrap_or(f64::NAN))
    }

    fn parse<E: serde::de::Error>(text: &str) -> Result<Option<f64>, E> {
        let t = text.trim();
        if t.is_empty() {
            return Ok(None);
        }
        t.parse()
            .map(Some)
            .map_err(|_| E::custom(format!("'{t}' is not a number")))
    }

    /// The same for optional numbers: `None` is an empty cell and an empty cell is `None`.
    pub mod optional {
        use serde::{Deserialize, Deserializer, Serializer};

        pub fn serialize<S: Serializer>(v: &Option<f64>, s: S) -> Result<S::Ok, S::Error> {
            s.serialize_str(&v.map_or(String::new(), super::super::num))
        }

        pub fn deserialize<'de, D: Deserializer<'de>>(d: D) -> Result<Option<f64>, D::Error> {
            let text = Option::<String>::deserialize(d)?;
            match text {
                None => Ok(None),
                Some(t) => super::parse(&t),
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use serde::{Deserialize, Serialize};

    #[derive(Debug, PartialEq, Serialize, Deserialize)]
    struct Row {
        #[serde(with = "cell")]
        x: f64,
        #[serde(with = "cell::optional", default)]
        y: Option<f64>,
        flag: bool,
    }

    #[test]
    fn typed_rows_write_and_read_back_with_the_num_format() {
        let rows = vec![
            Row {
                x: 14.0,
                y: Some(0.1 + 0.2),
                flag: true,
            },
            Row {
                x: f64::NAN,
                y: None,
                flag: false,
            },
        ];
        let bytes = csv_rows(&rows, &rows[0]);
        let text = String::from_utf8(bytes.clone()).unwrap();
        assert_eq!(text, "x,y,flag\n14,0.30000000000000004,true\n,,false\n");
        let back: Vec<Row> = csv::Reader::from_reader(bytes.as_slice())
            .deserialize()
            .collect::<Result<_, _>>()
            .unwrap();
        assert_eq!(back[0], rows[0]);
        assert!(back[1].x.is_nan() && back[1].y.is_none());
        assert_eq!(csv_rows(&rows[..0], &rows[0]), b"x,y,flag\n");
    }

    #[test]
    fn grid_values_are_written_as_the_decimals_they_stand_for() {
        assert_eq!(dec(0.35 + 0.113), "0.463");
        assert_eq!(dec(1.55 * 3.0 / 155.0), "0.03");
        assert_eq!(dec(0.1 + 0.2), "0.3");
        assert_eq!(dec(14.25), "14.25");
        assert_eq!(dec(-0.0), "0");
        assert_eq!(num(-0.0), "0");
        assert_eq!(dec(123456.789), "123456.789");
        assert_eq!(dec(-2.5e-7), "-0.00000025");
        assert_eq!(dec(f64::NAN), "");
        // Computed values keep every digit with num.
        assert_eq!(num(0.1 + 0.2), "0.30000000000000004");
    }
}
