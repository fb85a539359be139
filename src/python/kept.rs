//! What the Python module keeps between calls. A frame handler asks for the same things
//! every frame (the base sphere, each shell's build buffers, the edge finder's scratch);
//! kept, they are not made, allocated and faulted in again each time.

use std::sync::{Mutex, MutexGuard};

/// At most `N` values kept between calls, one a key; keeping one more drops the oldest.
/// Poisoning is ignored: a value is only ever taken whole or kept whole.
pub(crate) struct Kept<K, V, const N: usize> {
    slots: Mutex<Vec<(K, V)>>,
}

impl<K: PartialEq, V, const N: usize> Kept<K, V, N> {
    pub(crate) const fn new() -> Self {
        Kept {
            slots: Mutex::new(Vec::new()),
        }
    }

    fn slots(&self) -> MutexGuard<'_, Vec<(K, V)>> {
        self.slots.lock().unwrap_or_else(|e| e.into_inner())
    }

    /// The value kept for `key`, taken out: until it is kept again, another thread asking
    /// finds none (and makes its own).
    pub(crate) fn take(&self, key: &K) -> Option<V> {
        let mut slots = self.slots();
        let i = slots.iter().position(|(k, _)| k == key)?;
        Some(slots.remove(i).1)
    }

    /// Keeps `value` for `key`, unless a value is kept for `key` already (another
    /// thread's, kept meanwhile), which stays.
    pub(crate) fn keep(&self, key: K, value: V) {
        let mut slots = self.slots();
        if slots.iter().any(|(k, _)| *k == key) {
            return;
        }
        Self::push(&mut slots, key, value);
    }

    /// Adds `(key, value)` to `slots`, dropping the oldest when `N` are kept.
    fn push(slots: &mut Vec<(K, V)>, key: K, value: V) {
        if slots.len() == N {
            slots.remove(0);
        }
        slots.push((key, value));
    }
}

impl<K: PartialEq, V: Clone, const N: usize> Kept<K, V, N> {
    /// The value kept for `key`, or else `make()`'s, kept. It is made under the lock, so
    /// that threads asking at once make it once.
    pub(crate) fn shared(&self, key: K, make: impl FnOnce() -> V) -> V {
        let mut slots = self.slots();
        if let Some((_, v)) = slots.iter().find(|(k, _)| *k == key) {
            return v.clone();
        }
        let v = make();
        Self::push(&mut slots, key, v.clone());
        v
    }
}

#[cfg(test)]
mod tests {
    use super::Kept;

    #[test]
    fn kept_values_are_taken_once_and_the_oldest_goes() {
        let kept: Kept<u8, String, 2> = Kept::new();
        kept.keep(1, "a".into());
        kept.keep(1, "other".into()); // one is kept for 1: it stays
        kept.keep(2, "b".into());
        kept.keep(3, "c".into()); // full: 1's goes
        assert_eq!(kept.take(&1), None);
        assert_eq!(kept.take(&2).as_deref(), Some("b"));
        assert_eq!(kept.take(&2), None);
        assert_eq!(kept.take(&3).as_deref(), Some("c"));
        let mut made = 0;
        for _ in 0..3 {
            let v = kept.shared(4, || {
                made += 1;
                "d".to_string()
            });
            assert_eq!(v, "d");
        }
        assert_eq!(made, 1);
    }
}
