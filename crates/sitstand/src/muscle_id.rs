//! The identifier of the paper's eight muscle groups, [`Muscle`], like [`crate::joint::Joint`]
//! for the joints.
//!
//! A leaf module: it imports nothing but [`crate::joint`] (another leaf), so every stage of the
//! pipeline, the configuration first, can name a muscle without depending on the muscle model.
//! The model itself (curves, parameters, fibre-length table) is [`crate::muscle`], which comes
//! after the configuration in the data flow and re-exports these identifiers, so
//! `sitstand::muscle::Muscle` keeps working.

use serde::{Deserialize, Serialize};

/// One of the paper's eight muscle groups (Inai et al. 2018, Table 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Muscle {
    Iliopsoas,
    GluteusMaximus,
    Vastus,
    RectusFemoris,
    Hamstrings,
    TibialisAnterior,
    Soleus,
    Gastrocnemius,
}

/// Number of muscle groups per leg.
pub const MUSCLE_COUNT: usize = 8;

/// Number of (muscle, joint) pairs the muscles cross: [`Muscle::CROSSINGS`].
pub const CROSSING_COUNT: usize = 11;

impl Muscle {
    /// All muscles, in the order used by every array indexed by muscle (the paper's order).
    pub const ALL: [Muscle; MUSCLE_COUNT] = [
        Muscle::Iliopsoas,
        Muscle::GluteusMaximus,
        Muscle::Vastus,
        Muscle::RectusFemoris,
        Muscle::Hamstrings,
        Muscle::TibialisAnterior,
        Muscle::Soleus,
        Muscle::Gastrocnemius,
    ];

    /// Position in arrays indexed by muscle.
    pub const fn index(self) -> usize {
        self as usize
    }

    /// snake_case key used in configuration files, tables and CSV headers.
    pub const fn key(self) -> &'static str {
        match self {
            Muscle::Iliopsoas => "iliopsoas",
            Muscle::GluteusMaximus => "gluteus_maximus",
            Muscle::Vastus => "vastus",
            Muscle::RectusFemoris => "rectus_femoris",
            Muscle::Hamstrings => "hamstrings",
            Muscle::TibialisAnterior => "tibialis_anterior",
            Muscle::Soleus => "soleus",
            Muscle::Gastrocnemius => "gastrocnemius",
        }
    }

    /// Parses a key produced by [`Muscle::key`].
    pub fn from_key(key: &str) -> Option<Muscle> {
        Muscle::ALL.into_iter().find(|m| m.key() == key)
    }

    /// Human-readable name.
    pub const fn label(self) -> &'static str {
        match self {
            Muscle::Iliopsoas => "Iliopsoas",
            Muscle::GluteusMaximus => "Gluteus maximus",
            Muscle::Vastus => "Vastus",
            Muscle::RectusFemoris => "Rectus femoris",
            Muscle::Hamstrings => "Hamstrings",
            Muscle::TibialisAnterior => "Tibialis anterior",
            Muscle::Soleus => "Soleus",
            Muscle::Gastrocnemius => "Gastrocnemius",
        }
    }

    /// Every (muscle, joint) pair of the model, in [`Muscle::ALL`] order and each muscle's
    /// [`Muscle::joints`] order: the non-empty entries of Table 1.
    pub const CROSSINGS: [(Muscle, crate::joint::Joint); CROSSING_COUNT] = {
        use crate::joint::Joint::*;
        [
            (Muscle::Iliopsoas, Hip),
            (Muscle::GluteusMaximus, Hip),
            (Muscle::Vastus, Knee),
            (Muscle::RectusFemoris, Hip),
            (Muscle::RectusFemoris, Knee),
            (Muscle::Hamstrings, Hip),
            (Muscle::Hamstrings, Knee),
            (Muscle::TibialisAnterior, Ankle),
            (Muscle::Soleus, Ankle),
            (Muscle::Gastrocnemius, Knee),
            (Muscle::Gastrocnemius, Ankle),
        ]
    };

    /// The joints this muscle crosses in the paper's model (non-empty entries of Table 1).
    pub const fn joints(self) -> &'static [crate::joint::Joint] {
        use crate::joint::Joint::*;
        match self {
            Muscle::Iliopsoas | Muscle::GluteusMaximus => &[Hip],
            Muscle::Vastus => &[Knee],
            Muscle::RectusFemoris | Muscle::Hamstrings => &[Hip, Knee],
            Muscle::TibialisAnterior | Muscle::Soleus => &[Ankle],
            Muscle::Gastrocnemius => &[Knee, Ankle],
        }
    }
}
