//! The pages, their scripts and style sheet, embedded in the binary at build time: nothing is
//! read from disk or loaded from the network (no CDN, no web fonts: the system's sans-serif).

const FILES: &[(&str, &str, &str)] = &[
    (
        "index.html",
        "text/html; charset=utf-8",
        include_str!("../assets/index.html"),
    ),
    (
        "explore.html",
        "text/html; charset=utf-8",
        include_str!("../assets/explore.html"),
    ),
    (
        "recording.html",
        "text/html; charset=utf-8",
        include_str!("../assets/recording.html"),
    ),
    (
        "app.css",
        "text/css; charset=utf-8",
        include_str!("../assets/app.css"),
    ),
    (
        "common.js",
        "text/javascript; charset=utf-8",
        include_str!("../assets/common.js"),
    ),
    (
        "advice.js",
        "text/javascript; charset=utf-8",
        include_str!("../assets/advice.js"),
    ),
    (
        "explore.js",
        "text/javascript; charset=utf-8",
        include_str!("../assets/explore.js"),
    ),
    (
        "recording.js",
        "text/javascript; charset=utf-8",
        include_str!("../assets/recording.js"),
    ),
    (
        "video.js",
        "text/javascript; charset=utf-8",
        include_str!("../assets/video.js"),
    ),
];

/// An embedded file's text and content type.
pub fn get(name: &str) -> Option<(&'static str, &'static str)> {
    FILES
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|(_, kind, text)| (*text, *kind))
}

/// Every embedded file's name.
pub fn names() -> impl Iterator<Item = &'static str> {
    FILES.iter().map(|(n, _, _)| *n)
}

#[cfg(test)]
mod tests {
    #[test]
    fn no_asset_refers_to_another_host() {
        for name in super::names() {
            let (text, _) = super::get(name).unwrap();
            for bad in ["http://", "https://", "//cdn", "@import", "url(http"] {
                // The SVG namespace is an identifier, not a request.
                let clean = text.replace("http://www.w3.org/2000/svg", "");
                assert!(!clean.contains(bad), "{name} contains {bad}");
            }
        }
    }
}
