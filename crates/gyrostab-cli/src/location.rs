//! Positions in a TOML document: the line and column of a byte offset, of a
//! dotted key, and the key under an offset. They turn an error about a
//! field into one that points at the line the user has to fix.

use std::ops::Range;

use toml::Spanned;
use toml::de::{DeTable, DeValue};

use crate::error::Position;

/// The 1-based line and column (in characters) of byte `offset` in
/// `source`. An offset past the end gives the end of the text.
pub fn position(source: &str, offset: usize) -> Position {
    let mut offset = offset.min(source.len());
    while !source.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &source[..offset];
    let line = before.matches('\n').count() + 1;
    let line_start = before.rfind('\n').map_or(0, |index| index + 1);
    let column = source[line_start..offset].chars().count() + 1;
    Position { line, column }
}

/// The span of the key `path` (`["sea", "peak_period_s"]`) in `source`:
/// the key itself for a value, the table name for a table. `None` if the
/// document does not parse or holds no such key.
pub fn key_span(source: &str, path: &[&str]) -> Option<Range<usize>> {
    let document = DeTable::parse(source).ok()?;
    key_span_in(document.get_ref(), path)
}

fn key_span_in(table: &DeTable<'_>, path: &[&str]) -> Option<Range<usize>> {
    let (first, rest) = path.split_first()?;
    let (key, value) = table.iter().find(|(key, _)| key.get_ref() == first)?;
    if rest.is_empty() {
        return Some(key.span());
    }
    match value.get_ref() {
        DeValue::Table(inner) => key_span_in(inner, rest),
        // An array of tables (`[[seas]]`): the next part is the element's
        // index, counted from 0.
        DeValue::Array(items) => {
            let (index, rest) = rest.split_first()?;
            let item = items.get(index.parse::<usize>().ok()?)?;
            if rest.is_empty() {
                return Some(item.span());
            }
            match item.get_ref() {
                DeValue::Table(inner) => key_span_in(inner, rest),
                _ => None,
            }
        }
        _ => None,
    }
}

/// The position of the longest prefix of `path` present in `source`: the
/// key itself, or else its table, or else the start of the document.
pub fn locate(source: &str, path: &[&str]) -> Position {
    (1..=path.len())
        .rev()
        .find_map(|length| key_span(source, &path[..length]))
        .map_or(Position { line: 1, column: 1 }, |span| {
            position(source, span.start)
        })
}

/// The dotted key whose key or value holds byte `offset` (the innermost
/// one), e.g. `sea.seed` for an offset inside `seed = "one"` under
/// `[sea]`.
pub fn key_at(source: &str, offset: usize) -> Option<String> {
    let document = DeTable::parse(source).ok()?;
    let mut path = Vec::new();
    find_key(document.get_ref(), offset, &mut path);
    (!path.is_empty()).then(|| path.join("."))
}

fn find_key(table: &DeTable<'_>, offset: usize, path: &mut Vec<String>) {
    for (key, value) in table.iter() {
        if let DeValue::Table(inner) = value.get_ref() {
            let mut inner_path = Vec::new();
            find_key(inner, offset, &mut inner_path);
            if !inner_path.is_empty() || contains(key, offset) {
                path.push(key.get_ref().to_string());
                path.extend(inner_path);
                return;
            }
        } else if let DeValue::Array(items) = value.get_ref()
            && let Some((index, inner)) = items.iter().enumerate().find_map(|(index, item)| {
                let DeValue::Table(inner) = item.get_ref() else {
                    return None;
                };
                let mut inner_path = Vec::new();
                find_key(inner, offset, &mut inner_path);
                (!inner_path.is_empty()).then_some((index, inner_path))
            })
        {
            path.push(key.get_ref().to_string());
            path.push(index.to_string());
            path.extend(inner);
            return;
        } else if contains(key, offset) || contains(value, offset) {
            path.push(key.get_ref().to_string());
            return;
        }
    }
}

fn contains<T>(item: &Spanned<T>, offset: usize) -> bool {
    let span = item.span();
    span.start <= offset && offset < span.end.max(span.start + 1)
}

#[cfg(test)]
mod tests {
    use super::*;

    const DOCUMENT: &str = "duration_s = 150.0\n\n[sea]\nkind = \"jonswap\"\n  peak_period_s = 8.0\n\n[gyros.rotor]\nrim_length_m = 0.1\n";

    #[test]
    fn positions_count_lines_and_characters_from_one() {
        assert_eq!(position("abc", 0), Position { line: 1, column: 1 });
        assert_eq!(position("a\nbc", 3), Position { line: 2, column: 2 });
        // A multi-byte character counts as one column.
        assert_eq!(position("°x\ny", 2), Position { line: 1, column: 2 });
        assert_eq!(position("ab", 99), Position { line: 1, column: 3 });
    }

    #[test]
    fn keys_are_found_where_they_are_written() {
        let at = |path: &[&str]| key_span(DOCUMENT, path).map(|s| position(DOCUMENT, s.start));
        assert_eq!(at(&["duration_s"]), Some(Position { line: 1, column: 1 }));
        assert_eq!(at(&["sea"]), Some(Position { line: 3, column: 2 }));
        assert_eq!(
            at(&["sea", "peak_period_s"]),
            Some(Position { line: 5, column: 3 })
        );
        assert_eq!(
            at(&["gyros", "rotor", "rim_length_m"]),
            Some(Position { line: 8, column: 1 })
        );
        assert_eq!(at(&["sea", "gamma"]), None);
        // An absent key falls back to its table.
        assert_eq!(
            locate(DOCUMENT, &["sea", "gamma"]),
            Position { line: 3, column: 2 }
        );
        assert_eq!(
            locate(DOCUMENT, &["vessel", "beam_m"]),
            Position { line: 1, column: 1 }
        );
    }

    #[test]
    fn keys_in_an_array_of_tables_are_found_by_index() {
        let document =
            "units = 2\n\n[[seas]]\nname = \"a\"\n\n[[seas]]\nname = \"b\"\nweight = -1\n";
        let at = |path: &[&str]| locate(document, path);
        assert_eq!(
            at(&["seas", "1", "weight"]),
            Position { line: 8, column: 1 }
        );
        assert_eq!(at(&["seas", "0", "name"]), Position { line: 4, column: 1 });
        // An absent key of the second element falls back to that element.
        assert_eq!(at(&["seas", "1", "seed"]).line, 6);
        assert_eq!(key_span(document, &["seas", "2"]), None);
        let offset = document.find("-1").unwrap();
        assert_eq!(key_at(document, offset).as_deref(), Some("seas.1.weight"));
    }

    #[test]
    fn the_key_under_an_offset() {
        let offset = DOCUMENT.find("8.0").unwrap();
        assert_eq!(
            key_at(DOCUMENT, offset).as_deref(),
            Some("sea.peak_period_s")
        );
        let offset = DOCUMENT.find("0.1").unwrap();
        assert_eq!(
            key_at(DOCUMENT, offset).as_deref(),
            Some("gyros.rotor.rim_length_m")
        );
        assert_eq!(key_at(DOCUMENT, 0).as_deref(), Some("duration_s"));
    }
}
