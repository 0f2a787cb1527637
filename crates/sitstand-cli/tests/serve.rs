//! `sitstand serve` against the command line: the server is the real binary (`serve --port 0`,
//! the URL read from what it prints), every answer compared with the files the CLI writes for
//! the same inputs (`advise`, `reproduce`, `analyze --motion`, `advise --from-motion`), bad
//! inputs answered 4xx with the CLI's message, a full queue and a passed time limit answered 503
//! with Retry-After, Ctrl-C stopping it cleanly.

use std::io::{BufRead, BufReader, Read, Write};
use std::net::TcpStream;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

use serde_json::{json, Value};

const BIN: &str = env!("CARGO_BIN_EXE_sitstand");

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../tests/fixtures/recordings")
}

/// A running `sitstand serve`; SIGINT on drop.
struct Server {
    child: Child,
    addr: String,
    stderr: Option<std::process::ChildStderr>,
}

impl Server {
    fn start(args: &[&str]) -> Server {
        let mut child = Command::new(BIN)
            .args(["serve", "--port", "0"])
            .args(args)
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .expect("sitstand serve starts");
        let mut line = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        // "sitstand serve: open http://127.0.0.1:PORT/ (Ctrl-C stops)"
        let url = line
            .split_whitespace()
            .find(|w| w.starts_with("http://"))
            .unwrap_or_else(|| panic!("no URL in {line:?}"));
        let addr = url
            .trim_start_matches("http://")
            .trim_end_matches('/')
            .to_string();
        let stderr = child.stderr.take();
        Server {
            child,
            addr,
            stderr,
        }
    }

    fn interrupt(&mut self) -> (std::process::ExitStatus, String) {
        let status = Command::new("kill")
            .args(["-INT", &self.child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let deadline = Instant::now() + Duration::from_secs(10);
        loop {
            if let Some(s) = self.child.try_wait().unwrap() {
                let mut err = String::new();
                if let Some(mut e) = self.stderr.take() {
                    e.read_to_string(&mut err).unwrap();
                }
                return (s, err);
            }
            assert!(
                Instant::now() < deadline,
                "the server did not stop on SIGINT"
            );
            std::thread::sleep(Duration::from_millis(20));
        }
    }
}

impl Drop for Server {
    fn drop(&mut self) {
        if self.child.try_wait().ok().flatten().is_none() {
            let _ = Command::new("kill")
                .args(["-INT", &self.child.id().to_string()])
                .status();
            let _ = self.child.wait();
        }
    }
}

struct Answer {
    status: u16,
    headers: Vec<(String, String)>,
    body: Vec<u8>,
}

impl Answer {
    fn json(&self) -> Value {
        serde_json::from_slice(&self.body).unwrap_or_else(|e| {
            panic!(
                "{e}: {}",
                String::from_utf8_lossy(&self.body[..self.body.len().min(300)])
            )
        })
    }
    fn header(&self, name: &str) -> Option<&str> {
        self.headers
            .iter()
            .find(|(k, _)| k.eq_ignore_ascii_case(name))
            .map(|(_, v)| v.as_str())
    }
}

/// One HTTP/1.1 request on its own connection.
fn request(addr: &str, method: &str, path: &str, body: &[u8]) -> Answer {
    let mut s = TcpStream::connect(addr).unwrap();
    s.set_read_timeout(Some(Duration::from_secs(120))).unwrap();
    write!(
        s,
        "{method} {path} HTTP/1.1\r\nHost: {addr}\r\nContent-Type: application/json\r\nContent-Length: {}\r\nConnection: close\r\n\r\n",
        body.len()
    )
    .unwrap();
    s.write_all(body).unwrap();
    let mut raw = Vec::new();
    s.read_to_end(&mut raw).unwrap();
    let split = raw
        .windows(4)
        .position(|w| w == b"\r\n\r\n")
        .expect("a head");
    let head = String::from_utf8_lossy(&raw[..split]).to_string();
    let mut lines = head.lines();
    let status: u16 = lines
        .next()
        .unwrap()
        .split_whitespace()
        .nth(1)
        .unwrap()
        .parse()
        .unwrap();
    let headers: Vec<(String, String)> = lines
        .filter_map(|l| l.split_once(':'))
        .map(|(k, v)| (k.trim().to_string(), v.trim().to_string()))
        .collect();
    let mut body = raw[split + 4..].to_vec();
    if headers
        .iter()
        .any(|(k, v)| k.eq_ignore_ascii_case("transfer-encoding") && v.contains("chunked"))
    {
        body = dechunk(&body);
    }
    Answer {
        status,
        headers,
        body,
    }
}

fn dechunk(mut b: &[u8]) -> Vec<u8> {
    let mut out = Vec::new();
    loop {
        let end = b.windows(2).position(|w| w == b"\r\n").unwrap();
        let n = usize::from_str_radix(std::str::from_utf8(&b[..end]).unwrap().trim(), 16).unwrap();
        if n == 0 {
            return out;
        }
        out.extend_from_slice(&b[end + 2..end + 2 + n]);
        b = &b[end + 4 + n..];
    }
}

fn post(addr: &str, path: &str, body: &Value) -> Answer {
    request(addr, "POST", path, body.to_string().as_bytes())
}

fn cli(args: &[&str], cwd: &Path) -> std::process::Output {
    Command::new(BIN)
        .args(args)
        .current_dir(cwd)
        .output()
        .unwrap()
}

fn read_json(p: &Path) -> Value {
    serde_json::from_slice(&std::fs::read(p).unwrap()).unwrap()
}

fn cli_error(out: &std::process::Output) -> String {
    let e = String::from_utf8_lossy(&out.stderr);
    e.lines()
        .find_map(|l| l.strip_prefix("sitstand: error: "))
        .unwrap_or_else(|| panic!("no error line in {e}"))
        .to_string()
}

#[test]
fn the_api_answers_what_the_cli_writes() {
    let server = Server::start(&[]);
    let a = &server.addr;
    let dir = tempfile::tempdir().unwrap();

    // Advice: the same inputs as flags and as JSON.
    let out = cli(
        &[
            "advise",
            "--height-m",
            "1.62",
            "--mass-kg",
            "68",
            "--seat-height-m",
            "0.45",
            "--max-hip-flexion-deg",
            "100",
            "--movement-duration-s",
            "1.8",
            "--strength",
            "all=0.9",
            "--strength",
            "hip_extensors=0.8",
            "--trials",
            "10",
            "--out",
            "advice",
        ],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let body = json!({"height_m": 1.62, "mass_kg": 68, "seat_height_m": 0.45, "max_hip_flexion_deg": 100,
        "movement_duration_s": 1.8, "strength": {"hip_extensors": 0.8, "all": 0.9}, "trials": 10});
    let r = post(a, "/api/advice", &body);
    assert_eq!(r.status, 200);
    assert_eq!(r.header("content-type"), Some("application/json"));
    let answer = r.json();
    assert_eq!(
        answer["advice"],
        read_json(&dir.path().join("advice/advice.json"))
    );
    assert_eq!(
        answer["advice"]["effective"]["movement_duration_s"],
        json!(1.8)
    );
    for fig in ["advice_posture", "advice_movement"] {
        let svg =
            std::fs::read_to_string(dir.path().join(format!("advice/figures/{fig}.svg"))).unwrap();
        assert_eq!(answer["figures"][fig].as_str().unwrap(), svg, "{fig}");
    }
    assert!(answer["command"]
        .as_str()
        .unwrap()
        .contains("--strength all=0.9 --strength hip_extensors=0.8"));
    let advised = &answer["advised"];
    let n = advised["sticks"].as_array().unwrap().len();
    assert_eq!(n, advised["times_s"].as_array().unwrap().len());
    assert_eq!(n, advised["hjcf_n"].as_array().unwrap().len());
    let peak = advised["hjcf_n"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .fold(0.0, f64::max);
    let advised_peak = answer["advice"]["movement"]["peak_hjcf_n"]
        .as_f64()
        .unwrap();
    // The advice's search and the movement's detail solve the same frames (to the last bits).
    assert!(
        (peak - advised_peak).abs() <= 1e-9 * advised_peak,
        "{peak} {advised_peak}"
    );
    // The same request again: the cached answer, byte for byte.
    assert_eq!(post(a, "/api/advice", &body).body, r.body);

    // The study under other conditions: reproduce with the same values in a scenario file.
    std::fs::write(
        dir.path().join("study.toml"),
        "[chair]\nseat_height_m = 0.45\n[muscles.force_length]\nwidth = 0.6\n[postures]\nhip_x_step_cm = 2.0\ntrunk_step_deg = 2.0\n[muscles.vastus]\nstrength_scale = 0.8\n[muscles.rectus_femoris]\nstrength_scale = 0.8\n",
    )
    .unwrap();
    let out = cli(
        &["reproduce", "--config", "study.toml", "--out", "study"],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let r = post(
        a,
        "/api/study",
        &json!({"seat_height_m": 0.45, "force_length_width": 0.6, "grid": "coarse", "strength": {"knee_extensors": 0.8}}),
    );
    assert_eq!(r.status, 200);
    let answer = r.json();
    let summary = read_json(&dir.path().join("study/summary.json"));
    assert_eq!(answer["summary"], summary);
    assert_eq!(
        answer["comparison"],
        read_json(&dir.path().join("study/comparison.json"))
    );
    let svg = std::fs::read_to_string(
        dir.path()
            .join("study/figures/fig5a_hjcf_vs_seat_off_hip.svg"),
    )
    .unwrap();
    assert_eq!(
        answer["figures"]["fig5a_hjcf_vs_seat_off_hip"]
            .as_str()
            .unwrap(),
        svg
    );

    // A recording with its force file, and the advice for its person.
    let f = fixtures();
    for name in ["legs_rise.mot", "legs_rise_grf.mot"] {
        std::fs::copy(f.join(name), dir.path().join(name)).unwrap();
    }
    let out = cli(
        &[
            "analyze",
            "--motion",
            "legs_rise.mot",
            "--grf",
            "legs_rise_grf.mot",
            "--height-m",
            "1.74",
            "--out",
            "rec",
        ],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = cli(
        &[
            "advise",
            "--from-motion",
            "legs_rise.mot",
            "--grf",
            "legs_rise_grf.mot",
            "--height-m",
            "1.74",
            "--out",
            "from",
        ],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = |n: &str| std::fs::read_to_string(f.join(n)).unwrap();
    let r = post(
        a,
        "/api/recording",
        &json!({"motion": {"name": "legs_rise.mot", "text": text("legs_rise.mot")},
                "grf": {"name": "legs_rise_grf.mot", "text": text("legs_rise_grf.mot")},
                "height_m": 1.74}),
    );
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let answer = r.json();
    assert_eq!(
        answer["recording"],
        read_json(&dir.path().join("rec/recording.json"))
    );
    assert_eq!(
        answer["rises"][0],
        read_json(&dir.path().join("rec/rise_1/movement.json"))
    );
    assert_eq!(answer["rises"].as_array().unwrap().len(), 1);
    assert_eq!(
        answer["advice"]["advice"],
        read_json(&dir.path().join("from/advice.json"))
    );
    assert_eq!(
        answer["advice"]["from_motion"],
        read_json(&dir.path().join("from/from_motion.json"))
    );
    assert_eq!(
        answer["rows"].as_array().unwrap().len(),
        2,
        "one row per leg"
    );
    assert!(answer["figures"]["recordings_postures"]
        .as_str()
        .unwrap()
        .starts_with("<svg"));
}

#[test]
fn the_paper_calibrated_preset_answers_what_the_cli_writes_under_it() {
    let server = Server::start(&[]);
    let a = &server.addr;
    let dir = tempfile::tempdir().unwrap();
    let ok = |out: std::process::Output| {
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        )
    };

    // Advice: `--preset paper-calibrated` and `"preset": "paper-calibrated"`.
    ok(cli(
        &[
            "advise",
            "--preset",
            "paper-calibrated",
            "--height-m",
            "1.62",
            "--trials",
            "5",
            "--out",
            "cal",
        ],
        dir.path(),
    ));
    let r = post(
        a,
        "/api/advice",
        &json!({"preset": "paper-calibrated", "height_m": 1.62, "trials": 5}),
    );
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let answer = r.json();
    let advice = read_json(&dir.path().join("cal/advice.json"));
    assert_eq!(answer["advice"], advice);
    assert_eq!(advice["preset"], "paper-calibrated");
    assert!(advice["model"]
        .as_str()
        .unwrap()
        .starts_with("Model: PAPER-CALIBRATED preset"));
    for fig in ["advice_posture", "advice_movement"] {
        let svg =
            std::fs::read_to_string(dir.path().join(format!("cal/figures/{fig}.svg"))).unwrap();
        assert!(svg.contains("class=\"model-label\"") && svg.contains("PAPER-CALIBRATED"));
        assert_eq!(answer["figures"][fig].as_str().unwrap(), svg, "{fig}");
    }
    let command = answer["command"].as_str().unwrap();
    assert!(
        command.starts_with("sitstand advise --preset paper-calibrated --height-m 1.62"),
        "{command}"
    );
    // The literature preset named is the default, unlabelled.
    let lit = post(
        a,
        "/api/advice",
        &json!({"preset": "literature", "height_m": 1.62, "trials": 5}),
    )
    .json();
    let default = post(a, "/api/advice", &json!({"height_m": 1.62, "trials": 5})).json();
    assert_eq!(lit["advice"], default["advice"]);
    assert_eq!(lit["advice"]["preset"], "literature");
    assert!(!lit["figures"]["advice_posture"]
        .as_str()
        .unwrap()
        .contains("model-label"));
    assert_ne!(
        lit["advice"], answer["advice"],
        "the preset changes the advice"
    );

    // The study (the explore page): `--preset paper-calibrated reproduce` on the coarse grid.
    std::fs::write(
        dir.path().join("coarse.toml"),
        "[postures]\nhip_x_step_cm = 2.0\ntrunk_step_deg = 2.0\n",
    )
    .unwrap();
    ok(cli(
        &[
            "--preset",
            "paper-calibrated",
            "reproduce",
            "--config",
            "coarse.toml",
            "--out",
            "study",
        ],
        dir.path(),
    ));
    let r = post(
        a,
        "/api/study",
        &json!({"preset": "paper-calibrated", "grid": "coarse"}),
    );
    assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
    let answer = r.json();
    let summary = read_json(&dir.path().join("study/summary.json"));
    assert_eq!(answer["summary"], summary);
    assert_eq!(summary["provenance"]["preset"], "paper-calibrated");
    assert_eq!(
        answer["comparison"],
        read_json(&dir.path().join("study/comparison.json"))
    );
    assert_eq!(answer["conditions"]["force_length_width"], json!(0.8));
    for fig in [
        "fig5a_hjcf_vs_seat_off_hip",
        "fig5b_hjcf_vs_hip_moment",
        "fig5c_extensor_force_vs_seat_off_hip",
        "fig5d_hip_moment_vs_seat_off_hip",
    ] {
        let svg =
            std::fs::read_to_string(dir.path().join(format!("study/figures/{fig}.svg"))).unwrap();
        assert!(svg.contains("PAPER-CALIBRATED"), "{fig}");
        assert_eq!(answer["figures"][fig].as_str().unwrap(), svg, "{fig}");
    }
    // A width given overrides the preset's, as in a configuration file; still labelled.
    let r = post(
        a,
        "/api/study",
        &json!({"preset": "paper-calibrated", "grid": "coarse", "force_length_width": 0.6}),
    )
    .json();
    assert_eq!(r["conditions"]["force_length_width"], json!(0.6));
    assert_eq!(r["summary"]["provenance"]["preset"], "paper-calibrated");

    // The form's presets, and an unknown one: 400 naming the field and the allowed values.
    let d = request(a, "GET", "/api/defaults", b"").json();
    assert_eq!(d["presets"][1]["preset"], "paper-calibrated");
    assert_eq!(d["presets"][1]["force_length_width"], json!(0.8));
    for path in ["/api/advice", "/api/study"] {
        let r = post(a, path, &json!({"preset": "tuned"}));
        assert_eq!(r.status, 400, "{path}");
        let e = r.json();
        assert_eq!(e["argument"], "preset");
        let m = e["error"].as_str().unwrap();
        assert!(
            m.starts_with("preset: ")
                && m.contains("`literature`")
                && m.contains("`paper-calibrated`"),
            "{m}"
        );
    }
    let doc = request(a, "GET", "/api/openapi.json", b"").json();
    for schema in ["AdviceInput", "StudyInput"] {
        assert_eq!(
            doc["components"]["schemas"][schema]["properties"]["preset"]["enum"],
            json!(["literature", "paper-calibrated", null]),
            "{schema}"
        );
    }
}

/// Regression: `"trials": 0` (the advice form's "0 = none") answered 400 (`sensitivity.trials`
/// = 0 out of range), and a request without `trials` had no interval where `sitstand advise`
/// has its default one.
#[test]
fn regression_advice_trials_zero_and_left_out_are_the_clis() {
    let server = Server::start(&[]);
    let a = &server.addr;
    let dir = tempfile::tempdir().unwrap();
    for (args, body, dirname) in [
        (vec!["--trials", "0"], json!({"trials": 0}), "none"),
        (vec![], json!({}), "default"),
    ] {
        let mut argv = vec!["advise"];
        argv.extend(args);
        argv.extend(["--out", dirname]);
        let out = cli(&argv, dir.path());
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let r = post(a, "/api/advice", &body);
        assert_eq!(r.status, 200, "{}", String::from_utf8_lossy(&r.body));
        assert_eq!(
            r.json()["advice"],
            read_json(&dir.path().join(format!("{dirname}/advice.json"))),
            "{body}"
        );
    }
}

#[test]
fn bad_input_answers_4xx_with_the_clis_message() {
    let server = Server::start(&[]);
    let a = &server.addr;
    let dir = tempfile::tempdir().unwrap();
    // Out of range: the configuration's message, as the CLI prints it.
    let out = cli(&["advise", "--height-m", "9", "--out", "x"], dir.path());
    assert_eq!(out.status.code(), Some(2));
    let r = post(a, "/api/advice", &json!({"height_m": 9}));
    assert_eq!(r.status, 400);
    // The API names the request's field where the CLI names its flag; the rest is the same.
    assert_eq!(
        r.json()["error"].as_str().unwrap(),
        cli_error(&out).replacen("--height-m", "height_m", 1)
    );
    assert_eq!(r.json()["kind"], "input");
    // A strength value out of range.
    let out = cli(
        &["advise", "--strength", "vastus=-1", "--out", "x"],
        dir.path(),
    );
    let r = post(a, "/api/advice", &json!({"strength": {"vastus": -1}}));
    assert_eq!(r.status, 400);
    assert_eq!(
        r.json()["error"].as_str().unwrap(),
        cli_error(&out).replacen("--strength", "strength", 1)
    );
    // A malformed motion file: the same message naming the file.
    std::fs::write(dir.path().join("bad.mot"), "not a motion\n").unwrap();
    let out = cli(
        &["analyze", "--motion", "bad.mot", "--out", "x"],
        dir.path(),
    );
    assert_eq!(out.status.code(), Some(2));
    let r = post(
        a,
        "/api/recording",
        &json!({"motion": {"name": "bad.mot", "text": "not a motion\n"}}),
    );
    assert_eq!(r.status, 400);
    assert_eq!(r.json()["error"].as_str().unwrap(), cli_error(&out));
    // Unknown fields, wrong types, malformed JSON, unknown groups: named.
    for (body, needle) in [
        (r#"{"height":1.7}"#, "unknown field `height`"),
        (r#"{"height_m":"tall"}"#, "height_m"),
        (r#"{"strength":{"hips":0.5}}"#, "unknown group 'hips'"),
        (r#"{"trials":1000}"#, "trials"),
        ("{", "request body"),
        ("[1]", "request body"),
    ] {
        let r = request(a, "POST", "/api/advice", body.as_bytes());
        assert_eq!(r.status, 400, "{body}");
        let e = r.json()["error"].as_str().unwrap().to_string();
        assert!(e.contains(needle), "{body}: {e}");
    }
    let r = post(a, "/api/study", &json!({"grid": "fine"}));
    assert_eq!(r.status, 400);
    // Too large, no such page, wrong method: 413, 404, 405, each with a JSON message.
    let big = vec![b' '; 70 * 1024];
    assert_eq!(request(a, "POST", "/api/advice", &big).status, 413);
    let r = request(a, "GET", "/etc/passwd", b"");
    assert_eq!(r.status, 404);
    assert!(r.json()["error"].is_string());
    assert_eq!(request(a, "GET", "/assets/../Cargo.toml", b"").status, 404);
    assert_eq!(request(a, "GET", "/api/advice", b"").status, 405);
    // The pages, their assets and the API's description.
    for p in [
        "/",
        "/explore",
        "/recording",
        "/assets/app.css",
        "/assets/advice.js",
    ] {
        let r = request(a, "GET", p, b"");
        assert_eq!(r.status, 200, "{p}");
        assert!(r
            .header("content-security-policy")
            .unwrap()
            .contains("default-src 'self'"));
    }
    let doc = request(a, "GET", "/api/openapi.json", b"").json();
    for p in [
        "/api/advice",
        "/api/study",
        "/api/recording",
        "/api/defaults",
        "/api/health",
    ] {
        assert!(doc["paths"].get(p).is_some(), "{p} documented");
    }
}

#[test]
fn a_full_queue_and_the_time_limit_answer_503_and_ctrl_c_stops_cleanly() {
    // One worker, no queue: a second request while the first computes is refused at once.
    let mut server = Server::start(&["--workers", "1", "--queue", "0", "--cache-mb", "0"]);
    let a = server.addr.clone();
    let slow = {
        let a = a.clone();
        std::thread::spawn(move || post(&a, "/api/study", &json!({"mass_kg": 61})))
    };
    let deadline = Instant::now() + Duration::from_secs(10);
    while request(&a, "GET", "/api/health", b"").json()["admitted"] != json!(1) {
        assert!(
            Instant::now() < deadline,
            "the first request was never admitted"
        );
        std::thread::sleep(Duration::from_millis(2));
    }
    let r = post(&a, "/api/advice", &json!({"mass_kg": 62}));
    assert_eq!(r.status, 503);
    assert!(r.header("retry-after").unwrap().parse::<u64>().unwrap() > 0);
    assert!(r.json()["error"].as_str().unwrap().contains("busy"));
    assert_eq!(slow.join().unwrap().status, 200);
    assert_eq!(post(&a, "/api/advice", &json!({"mass_kg": 62})).status, 200);
    let (status, stderr) = server.interrupt();
    assert!(status.success(), "{status:?}: {stderr}");
    assert!(stderr.contains("stopped"), "{stderr}");

    // A time limit shorter than a study: stopped through the cancel flag, 503.
    let server = Server::start(&["--time-limit-s", "0.05", "--cache-mb", "0"]);
    let r = post(&server.addr, "/api/study", &json!({"mass_kg": 63}));
    assert_eq!(r.status, 503);
    assert!(r.header("retry-after").is_some());
    assert!(r.json()["error"].as_str().unwrap().contains("time limit"));
    // The worker is free again at once: a quick request still gets its answer.
    assert_eq!(
        request(&server.addr, "GET", "/api/health", b"").json()["admitted"],
        json!(0)
    );
}

#[test]
fn another_bind_address_warns_and_bad_limits_are_refused() {
    let mut server = Server::start(&["--bind", "0.0.0.0"]);
    let (_, stderr) = server.interrupt();
    assert!(
        stderr.contains("warning") && stderr.contains("reachable from other machines"),
        "{stderr}"
    );
    let server = Server::start(&[]);
    drop(server);
    let out = Command::new(BIN)
        .args(["serve", "--time-limit-s", "0"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--time-limit-s"));
}

/// Seen in a fresh-clone run of the test command started as a background job: the server did
/// not stop on SIGINT. A background job inherits SIGINT ignored, and the server installed its
/// handler only when it began waiting for the signal, after printing its URL; a SIGINT sent as
/// soon as the URL was read was ignored. The handlers are now installed before the URL is
/// printed. Here SIGINT is ignored by the parent (as for a background job) and sent the moment
/// the URL is read, many times over.
#[test]
fn regression_sigint_right_after_the_url_stops_a_server_started_with_sigint_ignored() {
    for _ in 0..10 {
        let mut child = Command::new("sh")
            .args(["-c", "trap '' INT; exec \"$0\" serve --port 0", BIN])
            .stdout(Stdio::piped())
            .stderr(Stdio::null())
            .spawn()
            .expect("sh starts sitstand serve");
        let mut line = String::new();
        BufReader::new(child.stdout.take().unwrap())
            .read_line(&mut line)
            .unwrap();
        assert!(line.contains("http://"), "{line:?}");
        let status = Command::new("kill")
            .args(["-INT", &child.id().to_string()])
            .status()
            .unwrap();
        assert!(status.success());
        let deadline = Instant::now() + Duration::from_secs(10);
        let exit = loop {
            if let Some(s) = child.try_wait().unwrap() {
                break s;
            }
            if Instant::now() > deadline {
                let _ = child.kill();
                panic!("the server did not stop on SIGINT");
            }
            std::thread::sleep(Duration::from_millis(20));
        };
        assert!(exit.success(), "{exit:?}");
    }
}

/// `POST /api/keypoints` (the recording page's video path) and `GET /pose/NAME`: the pose
/// estimator's files served from the folder given, and no other name; the keypoints' errors
/// those of `sitstand analyze` on the same keypoints' CSV; too many frames 422, too large 413.
#[test]
fn the_keypoints_endpoint_and_the_pose_files() {
    let pose = tempfile::tempdir().unwrap();
    std::fs::write(pose.path().join("pose.js"), "// the pose estimator\n").unwrap();
    std::fs::write(
        pose.path().join("pose_landmark_full.tflite"),
        [0u8, 1, 2, 3],
    )
    .unwrap();
    std::fs::write(pose.path().join("secret.txt"), "not served").unwrap();
    let dir = pose.path().to_str().unwrap();
    let server = Server::start(&["--pose-assets", dir, "--max-keypoints-mb", "0.5"]);
    let a = &server.addr;

    let r = request(a, "GET", "/pose/pose.js", b"");
    assert_eq!(r.status, 200);
    assert_eq!(r.body, b"// the pose estimator\n");
    assert!(r
        .header("content-type")
        .unwrap()
        .starts_with("text/javascript"));
    assert!(r.header("cache-control").unwrap().starts_with("max-age="));
    let r = request(a, "GET", "/pose/pose_landmark_full.tflite", b"");
    assert_eq!((r.status, r.body.as_slice()), (200, &[0u8, 1, 2, 3][..]));
    for p in [
        "/pose/secret.txt",
        "/pose/../Cargo.toml",
        "/pose/%2e%2e%2fCargo.toml",
        "/pose/..%2fsecret.txt",
        "/pose/",
    ] {
        assert_eq!(request(a, "GET", p, b"").status, 404, "{p}");
    }
    // A listed name missing from the folder: 404 saying to install again.
    let r = request(a, "GET", "/pose/pose_landmark_lite.tflite", b"");
    assert_eq!(r.status, 404);
    assert!(r.json()["error"]
        .as_str()
        .unwrap()
        .contains("pose-assets.sh"));
    let d = request(a, "GET", "/api/defaults", b"").json();
    assert_eq!(d["pose"]["available"], true);
    // The page's policy: WebAssembly and blob: video allowed, every request to this server.
    let csp = request(a, "GET", "/recording", b"")
        .header("content-security-policy")
        .unwrap()
        .to_string();
    assert!(csp.contains("'wasm-unsafe-eval'") && csp.contains("media-src 'self' blob:"));
    assert!(csp.contains("connect-src 'self';") && !csp.contains("http"));

    // The documented example: a person standing still, no rise; the CLI's message for the
    // keypoints' CSV (the names aside).
    let doc = request(a, "GET", "/api/openapi.json", b"").json();
    assert!(doc["paths"]["/api/keypoints"]["post"]["responses"]["422"].is_object());
    let example = doc["components"]["schemas"]["KeypointsInput"]["example"].clone();
    let r = post(a, "/api/keypoints", &example);
    assert_eq!(r.status, 400);
    let api_error = r.json()["error"].as_str().unwrap().to_string();
    assert!(api_error.contains("no rise found"), "{api_error}");
    let work = tempfile::tempdir().unwrap();
    let series =
        sitstand::api::KeypointSeries::from_json(&example["keypoints"].to_string()).unwrap();
    std::fs::write(work.path().join("standing.csv"), series.to_csv()).unwrap();
    let out = cli(
        &[
            "analyze",
            "standing.csv",
            "--side",
            "left",
            "--height-m",
            "1.7",
            "--out",
            "x",
        ],
        work.path(),
    );
    assert_eq!(out.status.code(), Some(2));
    assert_eq!(
        api_error.replace("'standing.mp4'", "'standing.csv'"),
        cli_error(&out)
    );

    // Wrong side, wrong format, unknown field: 400 naming the field.
    let mut bad = example.clone();
    bad["side"] = json!("up");
    let r = post(a, "/api/keypoints", &bad);
    assert_eq!(r.status, 400);
    assert!(r.json()["error"].as_str().unwrap().starts_with("side: "));
    let mut bad = example.clone();
    bad["keypoints"]["format"] = json!("openpose");
    let r = post(a, "/api/keypoints", &bad);
    assert_eq!(
        (r.status, r.json()["argument"].as_str()),
        (400, Some("keypoints"))
    );
    assert!(r.json()["error"]
        .as_str()
        .unwrap()
        .starts_with("keypoints: "));
    let mut bad = example.clone();
    bad["fps"] = json!(30);
    assert_eq!(post(a, "/api/keypoints", &bad).status, 400);

    // More frames than the server analyses: 422 saying how many are allowed.
    let frames: Vec<Value> = (0..9001)
        .map(|i| json!({"time_s": f64::from(i) / 30.0, "points": []}))
        .collect();
    let r = post(
        a,
        "/api/keypoints",
        &json!({"keypoints": {"format": "sitstand-keypoints", "version": 1, "frames": frames}}),
    );
    assert_eq!(r.status, 422);
    let e = r.json()["error"].as_str().unwrap().to_string();
    assert!(
        e.contains("9001 frames") && e.contains("at most 9000"),
        "{e}"
    );
    // A body over --max-keypoints-mb: 413.
    let big = vec![b' '; 600 * 1024];
    assert_eq!(request(a, "POST", "/api/keypoints", &big).status, 413);
}
