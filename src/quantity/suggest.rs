//! Did-you-mean: the closest accepted spelling by edit distance, offered only when it is close.

/// Levenshtein distance over Unicode scalar values.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut diagonal = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let substitution = diagonal + usize::from(ca != cb);
            diagonal = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(row[j + 1] + 1);
        }
    }
    row[b.len()]
}

/// The candidate closest to `found`, if it is close: a match ignoring case wins outright; otherwise,
/// for words of three characters or more, the smallest edit distance not above a third of the length
/// (at least 1) wins, the earliest candidate on ties so the answer is deterministic. Each candidate is `(spelling, answer)`: the answer is what
/// is suggested (the canonical spelling of the matched one).
pub(crate) fn closest<'a>(
    found: &str,
    candidates: impl Iterator<Item = (&'a str, &'a str)> + Clone,
) -> Option<String> {
    if found.is_empty() || found.chars().count() > 64 {
        return None;
    }
    let lower = found.to_lowercase();
    if let Some((_, answer)) = candidates
        .clone()
        .find(|(spelling, _)| spelling.to_lowercase() == lower)
    {
        return Some(answer.to_string());
    }
    // One- and two-letter words are one edit away from most short units: no guess for them.
    let len = found.chars().count();
    if len < 3 {
        return None;
    }
    let limit = (len / 3).max(1);
    let mut best: Option<(usize, &str)> = None;
    for (spelling, answer) in candidates {
        let d = edit_distance(found, spelling);
        if d <= limit && best.is_none_or(|(bd, _)| d < bd) {
            best = Some((d, answer));
        }
    }
    best.map(|(_, answer)| answer.to_string())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distance_counts_single_edits() {
        assert_eq!(edit_distance("deg", "deg"), 0);
        assert_eq!(edit_distance("degs", "deg"), 1);
        assert_eq!(edit_distance("dge", "deg"), 2);
        assert_eq!(edit_distance("", "abc"), 3);
        assert_eq!(edit_distance("µrad", "urad"), 1);
    }

    #[test]
    fn far_candidates_are_not_offered() {
        let c = [("deg", "deg"), ("Hz", "Hz")];
        assert_eq!(closest("hz", c.iter().copied()), Some("Hz".to_string()));
        assert_eq!(closest("degs", c.iter().copied()), Some("deg".to_string()));
        assert_eq!(closest("furlong", c.iter().copied()), None);
        assert_eq!(closest("B", c.iter().copied()), None);
    }
}
