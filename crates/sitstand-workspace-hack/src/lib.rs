//! No code: a dependency that unifies features across the workspace (see its Cargo.toml).
