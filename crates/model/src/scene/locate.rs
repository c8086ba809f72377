//! Locating things in TOML text: byte offset → line and column, and the dotted key path of a
//! `key = value` line. Used for every located error message (scene files and lessons).

/// 1-based line and column (in characters) of byte `offset` in `src`.
pub fn line_col(src: &str, offset: usize) -> (usize, usize) {
    let mut at = offset.min(src.len());
    while !src.is_char_boundary(at) {
        at -= 1;
    }
    let before = &src[..at];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map(|l| l.chars().count()).unwrap_or(0) + 1;
    (line, column)
}

/// The dotted key path (`material.shininess`, `light[1].cutoff`, `step[0].scene`) of the
/// `key = value` line holding byte `offset`, found from the text itself (TOML syntax and type
/// errors are reported by position only). Each `[[name]]` array table is counted, so its
/// entries read `name[i]`. Empty when the line is not a key/value pair.
pub fn key_at(src: &str, offset: usize) -> String {
    let mut offset = offset.min(src.len());
    while !src.is_char_boundary(offset) {
        offset -= 1;
    }
    let line_start = src[..offset].rfind('\n').map(|i| i + 1).unwrap_or(0);
    let line_end = src[offset..].find('\n').map(|i| offset + i).unwrap_or(src.len());
    let line = &src[line_start..line_end];
    let Some((key, _)) = line.split_once('=') else {
        return String::new();
    };
    let key = key.trim().trim_matches('"');
    if key.is_empty() || key.starts_with('[') || key.starts_with('#') {
        return String::new();
    }
    // The table in effect: the last header above, counting entries of each array table.
    let mut table = String::new();
    let mut counts: Vec<(String, usize)> = Vec::new();
    for l in src[..line_start].lines() {
        let t = l.trim();
        if let Some(name) = t
            .strip_prefix("[[")
            .and_then(|r| r.split_once("]]"))
            .map(|(n, _)| n.trim())
        {
            let i = match counts.iter_mut().find(|(n, _)| n == name) {
                Some((_, c)) => {
                    *c += 1;
                    *c - 1
                }
                None => {
                    counts.push((name.to_string(), 1));
                    0
                }
            };
            table = format!("{name}[{i}]");
        } else if let Some(name) = t
            .strip_prefix('[')
            .and_then(|r| r.split_once(']'))
            .map(|(n, _)| n.trim())
        {
            table = name.to_string();
        }
    }
    if table.is_empty() {
        key.to_string()
    } else {
        format!("{table}.{key}")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keys_and_positions() {
        let src = "model = 1\n[material]\nshininess = 2\n[[light]]\ntype = 3\n[[light]]\ncutoff = é\n";
        assert_eq!(key_at(src, 3), "model");
        assert_eq!(key_at(src, src.find("shininess").unwrap() + 2), "material.shininess");
        assert_eq!(key_at(src, src.find("cutoff").unwrap()), "light[1].cutoff");
        assert_eq!(key_at(src, src.find("[material]").unwrap()), "");
        assert_eq!(line_col(src, src.find("cutoff").unwrap()), (7, 1));
        // An offset inside a multi-byte character is moved back, not a panic.
        assert_eq!(line_col(src, src.find('é').unwrap() + 1), (7, 10));
    }
}
