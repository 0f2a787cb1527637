//! Why a seat-off posture was not adopted: a set of reasons, all that apply.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// One reason for rejecting a posture.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[repr(u8)]
pub enum Rejection {
    /// The leg (thigh + shank) cannot reach the seat-off hip position.
    Unreachable = 1,
    /// Seat-off hip flexion outside its window.
    HipWindow = 2,
    /// Seat-off knee flexion outside its window.
    KneeWindow = 4,
    /// Seat-off ankle dorsiflexion outside its window.
    AnkleWindow = 8,
    /// Seat-off hip flexion beyond the patient's hip-flexion limit.
    HipFlexionLimit = 16,
    /// The whole-body centre of mass leaves the base of support.
    Balance = 32,
}

impl Rejection {
    pub const ALL: [Rejection; 6] = [
        Rejection::Unreachable,
        Rejection::HipWindow,
        Rejection::KneeWindow,
        Rejection::AnkleWindow,
        Rejection::HipFlexionLimit,
        Rejection::Balance,
    ];

    /// snake_case key used in files.
    pub const fn key(self) -> &'static str {
        match self {
            Rejection::Unreachable => "unreachable",
            Rejection::HipWindow => "hip_window",
            Rejection::KneeWindow => "knee_window",
            Rejection::AnkleWindow => "ankle_window",
            Rejection::HipFlexionLimit => "hip_flexion_limit",
            Rejection::Balance => "balance",
        }
    }
}

/// A set of [`Rejection`]s.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Rejections(u8);

impl Rejections {
    pub fn insert(&mut self, r: Rejection) {
        self.0 |= r as u8;
    }
    pub fn contains(&self, r: Rejection) -> bool {
        self.0 & r as u8 != 0
    }
    pub fn is_empty(&self) -> bool {
        self.0 == 0
    }
    /// The reasons present, in [`Rejection::ALL`] order.
    pub fn iter(&self) -> impl Iterator<Item = Rejection> + '_ {
        Rejection::ALL.into_iter().filter(|r| self.contains(*r))
    }
    /// Keys joined by ';' ("" when adopted), as written to CSV.
    pub fn to_key_string(&self) -> String {
        self.iter()
            .map(Rejection::key)
            .collect::<Vec<_>>()
            .join(";")
    }
}

impl Serialize for Rejections {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(&self.to_key_string())
    }
}

impl<'de> Deserialize<'de> for Rejections {
    /// Reads the keys joined by ';' that [`Rejections::to_key_string`] writes.
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let text = String::deserialize(d)?;
        let mut set = Rejections::default();
        for key in text.split(';').filter(|k| !k.is_empty()) {
            let r = Rejection::ALL
                .into_iter()
                .find(|r| r.key() == key)
                .ok_or_else(|| serde::de::Error::custom(format!("unknown rejection '{key}'")))?;
            set.insert(r);
        }
        Ok(set)
    }
}
