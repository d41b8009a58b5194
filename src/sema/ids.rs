//! Node identity: facts about a shader are keyed by the tree node they are
//! about, never by its span or its name. Every token of a macro expansion
//! carries the invocation's span, so two identifiers of one expansion share a
//! span; they never share a node.
//!
//! The tree is built once by the syntax layer and never changed afterwards: its
//! nodes live in boxes and vectors that do not move while the `ParseOutput`
//! that owns them is alive. A `NodeId` is the node's address in that tree, so it
//! is stable for every analysis of one parse and means nothing across parses.

use lang_util::node::Node;
use lang_util::NodeContent;

/// The identity of one node of a parsed tree (an expression, a statement, an
/// identifier, a declaration). Not ordered: an address says nothing about where
/// a node is, and output must not depend on it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct NodeId(usize);

/// A map keyed by node: the facts of every analysis (an expression's type, an
/// identifier's symbol) are looked up here once per visit of a node, and the
/// default SipHash of those lookups was a twentieth of a big file's check.
pub type NodeMap<V> = std::collections::HashMap<NodeId, V, BuildNodeHasher>;

/// A set of nodes, with the same hasher as [`NodeMap`].
pub type NodeSet = std::collections::HashSet<NodeId, BuildNodeHasher>;

/// Builds [`NodeHasher`]s.
pub type BuildNodeHasher = std::hash::BuildHasherDefault<NodeHasher>;

/// The hash of a node's address: a multiplication, with the well-mixed high
/// bits turned down to the low ones the table indexes by. Addresses are not
/// chosen by the shader's author, so no keyed hash is needed against
/// crafted collisions.
#[derive(Default)]
pub struct NodeHasher(u64);

impl std::hash::Hasher for NodeHasher {
    fn finish(&self) -> u64 {
        self.0.rotate_left(26)
    }

    fn write(&mut self, bytes: &[u8]) {
        for &byte in bytes {
            self.0 = (self.0 ^ u64::from(byte)).wrapping_mul(0x9e37_79b9_7f4a_7c15);
        }
    }

    fn write_usize(&mut self, value: usize) {
        self.0 = (self.0 ^ value as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15);
    }
}

impl NodeId {
    pub fn of<T: NodeContent>(node: &Node<T>) -> NodeId {
        NodeId(node as *const Node<T> as usize)
    }
}

/// Facts recorded by node while an analysis walks (and may walk again: a
/// loop's body until a fixed point), where a later record of a node replaces
/// the earlier one. Two nodes never share an entry, even where a macro gives
/// them one span.
#[derive(Debug, Clone)]
pub struct Recorded<K, V> {
    index: std::collections::HashMap<K, usize, BuildNodeHasher>,
    items: Vec<V>,
}

impl<K, V> Default for Recorded<K, V> {
    fn default() -> Self {
        Recorded {
            index: Default::default(),
            items: Vec::new(),
        }
    }
}

impl<K: std::hash::Hash + Eq, V> Recorded<K, V> {
    /// Records `value` for `key`, replacing what an earlier walk recorded.
    pub fn insert(&mut self, key: K, value: V) {
        match self.index.entry(key) {
            std::collections::hash_map::Entry::Occupied(slot) => self.items[*slot.get()] = value,
            std::collections::hash_map::Entry::Vacant(slot) => {
                slot.insert(self.items.len());
                self.items.push(value);
            }
        }
    }

    /// The facts in the order of `position` (a source position), those of
    /// one position in the order they were first recorded: the walk's order,
    /// which is the source order of the expanded tokens.
    pub fn into_sorted<P: Ord>(self, position: impl Fn(&V) -> P) -> Vec<V> {
        let mut items = self.items;
        items.sort_by_key(|item| position(item));
        items
    }
}
