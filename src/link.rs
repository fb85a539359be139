//! A link's parameters: the fragment of the page's address (`#seed=7&sea_level=10`), the
//! table's keys with `%XX` escapes. Reading one applies each pair by the table's rules, as
//! `--set` does; a refused one keeps its default and gives the table's message. The viewer
//! (`viewer::link`) adds its view keys; the `link_fragment` fuzz target reads it as a page
//! would.

use crate::ParamError;
use crate::params::Params;

/// What a link gave: its parameters (the defaults where a pair was refused), the pairs of
/// the keys the caller claimed (`other_keys`, in order), and one message per refusal.
#[derive(Clone, Debug, PartialEq)]
pub struct Fragment {
    pub params: Params,
    pub other: Vec<(String, String)>,
    pub errors: Vec<String>,
}

/// `text` with the characters that a fragment's `key=value&...` cannot hold as `%XX`.
pub fn escape(text: &str) -> String {
    let mut out = String::new();
    for b in text.bytes() {
        match b {
            b'A'..=b'Z' | b'a'..=b'z' | b'0'..=b'9' | b'-' | b'_' | b'.' | b'~' | b'+' => {
                out.push(b as char)
            }
            _ => out.push_str(&format!("%{b:02X}")),
        }
    }
    out
}

/// `%XX` decoded (a malformed escape stays as written).
pub fn unescape(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = Vec::with_capacity(bytes.len());
    let mut i = 0;
    while i < bytes.len() {
        let hex = bytes.get(i + 1..i + 3).and_then(|h| {
            std::str::from_utf8(h)
                .ok()
                .and_then(|h| u8::from_str_radix(h, 16).ok())
        });
        match (bytes[i], hex) {
            (b'%', Some(b)) => {
                out.push(b);
                i += 3;
            }
            (b, _) => {
                out.push(b);
                i += 1;
            }
        }
    }
    String::from_utf8_lossy(&out).into_owned()
}

/// The fragment's `(key, value)` pairs (with or without `#`), decoded; empty pairs (`&&`,
/// `&=&`) are skipped, and a key without `=` has the empty value.
pub fn pairs(link: &str) -> Vec<(String, String)> {
    let link = link.strip_prefix('#').unwrap_or(link);
    link.split('&')
        .map(|part| match part.split_once('=') {
            Some((k, v)) => (unescape(k), unescape(v)),
            None => (unescape(part), String::new()),
        })
        .filter(|(k, v)| !(k.is_empty() && v.is_empty()))
        .collect()
}

/// The fragment's pairs of the parameters of `params` that differ from the defaults.
pub fn write(params: &Params) -> Vec<String> {
    let defaults = Params::default();
    Params::specs()
        .iter()
        .filter_map(|spec| {
            let now = params.value_text(spec.key);
            (now != defaults.value_text(spec.key)).then(|| format!("{}={}", spec.key, escape(&now)))
        })
        .collect()
}

/// Reads `link` over the defaults. Each pair of a table key is applied, validated and
/// checked against the memory; a refused one keeps its default and gives the table's
/// message. The pairs of `other_keys` are handed back in order. Unknown keys are named
/// together in one message that lists the known keys once.
pub fn read(link: &str, other_keys: &[&str]) -> Fragment {
    let mut f = Fragment {
        params: Params::default(),
        other: Vec::new(),
        errors: Vec::new(),
    };
    let mut unknown = Vec::new();
    for (key, value) in pairs(link) {
        if other_keys.contains(&key.as_str()) {
            f.other.push((key, value));
            continue;
        }
        let mut p = f.params.clone();
        let done = p
            .set(&key, &value)
            .and_then(|_| p.validate())
            .and_then(|_| crate::memory::check(&p));
        match done {
            Ok(()) => f.params = p,
            Err(ParamError::UnknownKey { key, .. }) => unknown.push(format!("`{key}`")),
            Err(e) => f.errors.push(e.to_string()),
        }
    }
    if !unknown.is_empty() {
        let mut known: Vec<&str> = Params::specs().iter().map(|s| s.key).collect();
        known.extend(other_keys);
        f.errors.push(format!(
            "unknown parameter{} {}; known: {}",
            if unknown.len() == 1 { "" } else { "s" },
            unknown.join(", "),
            known.join(", ")
        ));
    }
    f
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_refusal_once_and_the_known_keys_once() {
        let f = read(
            "#seed=abc&sea_level=1e9&foo=1&&=&%zz&segments=2.5",
            &["shading"],
        );
        assert_eq!(f.params, Params::default());
        assert_eq!(f.errors.len(), 4, "{:#?}", f.errors);
        assert!(f.errors[0].contains("`seed`") && f.errors[0].contains("`abc`"));
        assert!(f.errors[1].contains("`sea_level`"));
        assert!(f.errors[2].contains("`segments`") && f.errors[2].contains("`2.5`"));
        let last = &f.errors[3];
        assert!(
            last.starts_with("unknown parameters `foo`, `%zz`; known: "),
            "{last}"
        );
        assert_eq!(last.matches("sea_level").count(), 1, "{last}");
        assert!(last.ends_with(", shading"), "{last}");
        assert!(!f.errors.iter().any(|e| e.contains("``")), "{:?}", f.errors);
    }

    #[test]
    fn a_written_link_reads_back() {
        let mut p = Params::default();
        p.set("seed", "7").unwrap();
        p.set("cloud_color", "#102030").unwrap();
        let link = write(&p).join("&");
        assert!(link.contains("cloud_color=%23102030"), "{link}");
        let f = read(&link, &[]);
        assert_eq!((f.params, f.errors), (p, vec![]));
    }

    #[test]
    fn escapes_round_trip() {
        for text in ["#a0b1c2", "a b&c=d%", "plain"] {
            assert_eq!(unescape(&escape(text)), text);
        }
        assert_eq!(unescape("%zz%4"), "%zz%4");
    }
}
