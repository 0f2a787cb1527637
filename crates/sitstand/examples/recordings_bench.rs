//! Writes N five-second recordings at 100 Hz for the `sitstand analyze` benchmark (BENCHMARKS.md):
//! windows of the OpenCap fixture (tests/fixtures/recordings/opencap.mot, written by OpenSim),
//! each starting 0–29 frames later than the last and with its trunk lean scaled by 0.9–1.1, so no
//! two files are alike. Each holds one full rise between seated and standing frames.
//!
//!     cargo run --release -p sitstand --example recordings_bench -- 1000 /tmp/recordings
//!     time target/release/sitstand analyze /tmp/recordings --no-figures --out /tmp/analysed

use std::path::PathBuf;

use sitstand::interop::sto::StoTable;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let n: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(1000);
    let dir = PathBuf::from(args.get(2).map_or("/tmp/recordings", String::as_str));
    let source = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("../../tests/fixtures/recordings/opencap.mot");
    let full = StoTable::parse(&std::fs::read_to_string(&source).expect("the fixture")).unwrap();
    std::fs::create_dir_all(&dir).unwrap();
    let frames = 500;
    for k in 0..n {
        let start = k % 30;
        let scale = 0.9 + 0.2 * ((k * 7919) % 1000) as f64 / 999.0;
        let mut t = StoTable::new(full.name.clone(), full.in_degrees, full.labels.clone());
        t.metadata = full.metadata.clone();
        for i in start..start + frames {
            let mut row: Vec<f64> = full.columns.iter().map(|c| c[i]).collect();
            for (j, l) in full.labels.iter().enumerate() {
                if l == "lumbar_extension" {
                    row[j] *= scale;
                }
            }
            t.push_row((i - start) as f64 / 100.0, &row);
        }
        std::fs::write(
            dir.join(format!("recording_{k:04}.mot")),
            t.to_sto_string().unwrap(),
        )
        .unwrap();
    }
    eprintln!(
        "wrote {n} recordings of {frames} frames under {}",
        dir.display()
    );
}
