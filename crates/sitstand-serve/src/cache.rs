//! Answers to identical requests, kept in memory (never on disk) up to a byte budget, the least
//! recently used dropped first. Every computation is deterministic (same inputs, same bytes), so
//! a cached answer is exactly the one a new computation would give. The key is the request as
//! the server understood it (its canonical JSON), so two spellings of the same inputs share one
//! entry.

use std::collections::VecDeque;
use std::sync::Mutex;

use axum::body::Bytes;

#[derive(Debug)]
pub struct Cache {
    budget: usize,
    entries: Mutex<VecDeque<(String, Bytes)>>,
}

impl Cache {
    pub fn new(budget_bytes: usize) -> Cache {
        Cache {
            budget: budget_bytes,
            entries: Mutex::new(VecDeque::new()),
        }
    }

    fn lock(&self) -> std::sync::MutexGuard<'_, VecDeque<(String, Bytes)>> {
        // A panic while holding the lock cannot leave the queue half-updated (each operation is
        // one push or remove), so a poisoned lock is still usable.
        self.entries.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The answer for `key`, marked as used most recently.
    pub fn get(&self, key: &str) -> Option<Bytes> {
        let mut e = self.lock();
        let i = e.iter().position(|(k, _)| k == key)?;
        let entry = e.remove(i)?;
        let value = entry.1.clone();
        e.push_back(entry);
        Some(value)
    }

    /// Keeps `value` for `key` (not when it alone exceeds the budget).
    pub fn put(&self, key: String, value: Bytes) {
        let size = |k: &String, v: &Bytes| k.len() + v.len();
        if size(&key, &value) > self.budget {
            return;
        }
        let mut e = self.lock();
        e.retain(|(k, _)| *k != key);
        e.push_back((key, value));
        let mut total: usize = e.iter().map(|(k, v)| size(k, v)).sum();
        while total > self.budget {
            match e.pop_front() {
                Some((k, v)) => total -= size(&k, &v),
                None => break,
            }
        }
    }

    /// Bytes held now.
    pub fn bytes(&self) -> usize {
        self.lock().iter().map(|(k, v)| k.len() + v.len()).sum()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn keeps_the_most_recently_used_within_its_budget() {
        let c = Cache::new(30);
        c.put("a".into(), Bytes::from(vec![0; 9]));
        c.put("b".into(), Bytes::from(vec![1; 9]));
        c.put("c".into(), Bytes::from(vec![2; 9]));
        assert!(c.get("a").is_some()); // a is now the most recent
        c.put("d".into(), Bytes::from(vec![3; 9]));
        assert!(c.get("b").is_none(), "the least recently used went first");
        assert_eq!(c.get("a").unwrap()[0], 0);
        assert!(c.bytes() <= 30);
        c.put("huge".into(), Bytes::from(vec![0; 100]));
        assert!(c.get("huge").is_none());
        let none = Cache::new(0);
        none.put("a".into(), Bytes::from(vec![0; 1]));
        assert!(none.get("a").is_none());
    }
}
