//! Gmsh MSH reader: versions 4.1 and 2.x, ASCII, 3-node (type 2) or 6-node (type 9) triangles.
//!
//! What it builds: the nodes used by the triangles (renumbered in ascending tag order), the
//! triangles in ascending tag order, each turned counter-clockwise if the file has it clockwise,
//! neighbours, and boundary edges = the sides without neighbour. A boundary side covered by a line
//! element (type 1 or 8) takes the marker of that line's physical group: the number `M` of a
//! physical name `"marker M"` when there is one (what the writers emit), else the physical tag;
//! uncovered sides and lines without a physical group get marker 1. Boundary edges covered by
//! lines come first, in line tag order. Node markers follow the mesh convention (a boundary node
//! takes the marker of the boundary edge that starts there).
//!
//! Point elements (type 15) are ignored; any other element type, binary files, other versions,
//! and nodes off the plane `z = 0` are errors. Every error names the 1-based line.

use super::topology::{assemble, Imported, DEFAULT_MARKER};
use crate::error::{Error, Result};
use crate::mesh::{Mesh, NONE};
use crate::sort::{i64_key, sort_keyed};

/// The value given last for each tag, as a map's `insert` keeps it, without a map: `(key, index)`
/// pairs sorted by the crate's shared sort (ties by index, so the last entry of a tag ends its
/// run) and a binary search. [`LastByTag::sort`] must follow the pushes that [`LastByTag::get`]
/// is to see.
struct LastByTag<V> {
    keys: Vec<(u64, u32)>,
    values: Vec<V>,
}

impl<V> LastByTag<V> {
    fn new() -> Self {
        LastByTag { keys: Vec::new(), values: Vec::new() }
    }

    fn push(&mut self, tag: i64, value: V) {
        self.keys.push((i64_key(tag), self.values.len() as u32));
        self.values.push(value);
    }

    fn sort(&mut self) {
        sort_keyed(&mut self.keys);
    }

    fn get(&self, tag: i64) -> Option<&V> {
        let key = i64_key(tag);
        let end = self.keys.partition_point(|p| p.0 <= key);
        let &(k, i) = self.keys.get(end.checked_sub(1)?)?;
        (k == key).then(|| &self.values[i as usize])
    }
}

/// Whitespace-separated tokens with their line numbers; `"…"` is one token (physical names).
struct Tokens<'a> {
    text: &'a str,
    pos: usize,
    line: usize,
}

fn bad(line: usize, message: impl Into<String>) -> Error {
    Error::InvalidMesh { line, message: message.into() }
}

// The readers are cold code: their helpers stay out of line (`#[inline(never)]`) rather than
// being copied, with their error formatting, into every call site (2 KB of the wasm file).
impl<'a> Tokens<'a> {
    fn new(text: &'a str) -> Self {
        Tokens { text, pos: 0, line: 1 }
    }

    fn skip_space(&mut self) {
        let bytes = self.text.as_bytes();
        while let Some(&c) = bytes.get(self.pos) {
            if c == b'\n' {
                self.line += 1;
            } else if !c.is_ascii_whitespace() {
                break;
            }
            self.pos += 1;
        }
    }

    /// The next token and its line, or `None` at the end.
    fn next(&mut self) -> Option<(&'a str, usize)> {
        self.skip_space();
        let bytes = self.text.as_bytes();
        let start = self.pos;
        let line = self.line;
        if start >= bytes.len() {
            return None;
        }
        if bytes[start] == b'"' {
            let close =
                bytes[start + 1..].iter().position(|&c| c == b'"' || c == b'\n').map(|i| start + 1 + i);
            match close {
                Some(c) if bytes[c] == b'"' => {
                    self.pos = c + 1;
                    return Some((self.slice(start, c + 1), line));
                }
                _ => {} // unterminated: fall through to a plain token
            }
        }
        while let Some(&c) = bytes.get(self.pos) {
            if c.is_ascii_whitespace() {
                break;
            }
            self.pos += 1;
        }
        Some((self.slice(start, self.pos), line))
    }

    /// `text[start..end]`. Tokens are cut at ASCII bytes only, so always at char boundaries: the
    /// checked `get` spares the wasm file core's panic message for a bad cut (its Unicode tables).
    fn slice(&self, start: usize, end: usize) -> &'a str {
        self.text.get(start..end).unwrap_or_default()
    }

    /// The next token, or an error saying what was expected at the end of the file.
    #[inline(never)]
    fn want(&mut self, what: &str) -> Result<(&'a str, usize)> {
        let line = self.line;
        self.next().ok_or_else(|| bad(line, format!("the file ends where {what} was expected")))
    }

    #[inline(never)]
    fn int(&mut self, what: &str) -> Result<(i64, usize)> {
        let (t, line) = self.want(what)?;
        t.parse::<i64>()
            .map(|v| (v, line))
            .map_err(|_| bad(line, format!("{what}: \"{t}\" is not an integer")))
    }

    #[inline(never)]
    fn count(&mut self, what: &str) -> Result<(usize, usize)> {
        let (v, line) = self.int(what)?;
        usize::try_from(v).map(|c| (c, line)).map_err(|_| bad(line, format!("{what}: {v} is negative")))
    }

    #[inline(never)]
    fn float(&mut self, what: &str) -> Result<f64> {
        let (t, line) = self.want(what)?;
        match t.parse::<f64>() {
            Ok(v) if v.is_finite() => Ok(v),
            _ => Err(bad(line, format!("{what}: \"{t}\" is not a finite number"))),
        }
    }

    /// Consumes `$End<name>`.
    #[inline(never)]
    fn end(&mut self, name: &str) -> Result<()> {
        let (t, line) = self.want(&format!("$End{name}"))?;
        if t.strip_prefix("$End") == Some(name) {
            Ok(())
        } else {
            Err(bad(line, format!("expected $End{name}, found \"{t}\"")))
        }
    }

    /// Skips to just after the line `$End<name>`.
    #[inline(never)]
    fn skip_section(&mut self, name: &str, start_line: usize) -> Result<()> {
        let end = format!("$End{name}");
        let rest = self.slice(self.pos, self.text.len());
        let mut offset = 0;
        for l in rest.split_inclusive('\n') {
            offset += l.len();
            self.line += l.ends_with('\n') as usize;
            if l.trim() == end {
                self.pos += offset;
                return Ok(());
            }
        }
        Err(bad(start_line, format!("section ${name} has no {end}")))
    }
}

/// A small capacity hint that a file cannot inflate past its own size.
fn cap(count: usize, text: &str) -> usize {
    count.min(text.len() / 2 + 1)
}

/// Nodes per element of the types this reader accepts.
fn nodes_of(ty: i64) -> Option<usize> {
    match ty {
        1 => Some(2),
        2 => Some(3),
        8 => Some(3),
        9 => Some(6),
        15 => Some(1),
        _ => None,
    }
}

fn unsupported(ty: i64, line: usize) -> Error {
    bad(line, format!("element type {ty} is not supported (only triangles 2, 9, lines 1, 8 and points 15)"))
}

/// One element read from the file: tag, type, node tags, physical tag (0 = none), line.
struct Elem {
    tag: i64,
    ty: i64,
    nodes: Vec<i64>,
    phys: i64,
    line: usize,
}

/// Reads a Gmsh MSH file (4.1 or 2.x, ASCII). See the module documentation.
pub fn read_msh(text: &str) -> Result<Mesh> {
    let mut tk = Tokens::new(text);
    let mut version: Option<u8> = None; // 2 or 4
                                        // Only the names of dimension 1 (lines) are ever looked up; entities by dimension 0..=3.
    let mut line_names: LastByTag<String> = LastByTag::new();
    let mut entity_phys: [LastByTag<i64>; 4] = std::array::from_fn(|_| LastByTag::new());
    let mut nodes: Vec<(i64, f64, f64, usize)> = Vec::new();
    let mut elems: Vec<Elem> = Vec::new();
    let mut saw_nodes = false;
    let mut saw_elements = false;

    while let Some((t, line)) = tk.next() {
        let Some(name) = t.strip_prefix('$') else {
            return Err(bad(line, format!("expected a section such as $Nodes, found \"{t}\"")));
        };
        if version.is_none() && name != "MeshFormat" {
            return Err(bad(line, "the file must start with $MeshFormat"));
        }
        match name {
            "MeshFormat" => {
                if version.is_some() {
                    return Err(bad(line, "a second $MeshFormat"));
                }
                let (v, vl) = tk.want("the format version")?;
                version = Some(match v {
                    "4.1" => 4,
                    "2" | "2.0" | "2.1" | "2.2" => 2,
                    _ => return Err(bad(vl, format!("MSH version {v} is not supported (use 4.1 or 2.2)"))),
                });
                let (ft, fl) = tk.int("the file type")?;
                if ft != 0 {
                    return Err(bad(fl, "binary MSH files are not supported (save as ASCII)"));
                }
                tk.int("the data size")?;
                tk.end(name)?;
            }
            "PhysicalNames" => {
                let (count, _) = tk.count("the number of physical names")?;
                for _ in 0..count {
                    let (dim, _) = tk.int("a physical dimension")?;
                    let (tag, _) = tk.int("a physical tag")?;
                    let (s, _) = tk.want("a physical name")?;
                    let s = s.strip_prefix('"').and_then(|s| s.strip_suffix('"')).unwrap_or(s);
                    if dim == 1 {
                        line_names.push(tag, s.to_string());
                    }
                }
                tk.end(name)?;
            }
            "Entities" if version == Some(4) => {
                let mut counts = [0usize; 4];
                for c in counts.iter_mut() {
                    *c = tk.count("an entity count")?.0;
                }
                for (dim, &count) in counts.iter().enumerate() {
                    for _ in 0..count {
                        let (tag, _) = tk.int("an entity tag")?;
                        let coords = if dim == 0 { 3 } else { 6 };
                        for _ in 0..coords {
                            tk.float("an entity coordinate")?;
                        }
                        let (np, _) = tk.count("the number of physical tags")?;
                        for j in 0..np {
                            let (p, _) = tk.int("a physical tag")?;
                            if j == 0 {
                                entity_phys[dim].push(tag, p);
                            }
                        }
                        if dim > 0 {
                            let (nbound, _) = tk.count("the number of bounding entities")?;
                            for _ in 0..nbound {
                                tk.int("a bounding entity tag")?;
                            }
                        }
                    }
                }
                entity_phys.iter_mut().for_each(LastByTag::sort);
                tk.end(name)?;
            }
            "Nodes" => {
                if saw_nodes {
                    return Err(bad(line, "a second $Nodes section"));
                }
                saw_nodes = true;
                if version == Some(4) {
                    let (blocks, _) = tk.count("the number of node blocks")?;
                    let (total, _) = tk.count("the number of nodes")?;
                    tk.int("the smallest node tag")?;
                    tk.int("the largest node tag")?;
                    nodes.reserve(cap(total, text));
                    for _ in 0..blocks {
                        let (dim, _) = tk.int("an entity dimension")?;
                        tk.int("an entity tag")?;
                        let (parametric, pl) = tk.int("the parametric flag")?;
                        let (count, _) = tk.count("the number of nodes in the block")?;
                        let extra = match (parametric, dim) {
                            (0, _) => 0,
                            (1, 0..=2) => dim as usize,
                            _ => return Err(bad(pl, "unsupported parametric node block")),
                        };
                        let first = nodes.len();
                        for _ in 0..count {
                            let (tag, tl) = tk.int("a node tag")?;
                            nodes.push((tag, 0.0, 0.0, tl));
                        }
                        for node in &mut nodes[first..] {
                            let x = tk.float("a node x")?;
                            let y = tk.float("a node y")?;
                            let z = tk.float("a node z")?;
                            if z != 0.0 {
                                return Err(bad(tk.line, "node z must be 0 (only planar meshes in z = 0)"));
                            }
                            for _ in 0..extra {
                                tk.float("a node parameter")?;
                            }
                            node.1 = x;
                            node.2 = y;
                        }
                    }
                } else {
                    let (count, _) = tk.count("the number of nodes")?;
                    nodes.reserve(cap(count, text));
                    for _ in 0..count {
                        let (tag, tl) = tk.int("a node tag")?;
                        let x = tk.float("a node x")?;
                        let y = tk.float("a node y")?;
                        let z = tk.float("a node z")?;
                        if z != 0.0 {
                            return Err(bad(tl, "node z must be 0 (only planar meshes in z = 0)"));
                        }
                        nodes.push((tag, x, y, tl));
                    }
                }
                tk.end(name)?;
            }
            "Elements" => {
                if saw_elements {
                    return Err(bad(line, "a second $Elements section"));
                }
                saw_elements = true;
                if version == Some(4) {
                    let (blocks, _) = tk.count("the number of element blocks")?;
                    let (total, _) = tk.count("the number of elements")?;
                    tk.int("the smallest element tag")?;
                    tk.int("the largest element tag")?;
                    elems.reserve(cap(total, text));
                    for _ in 0..blocks {
                        let (dim, _) = tk.int("an entity dimension")?;
                        let (entity, _) = tk.int("an entity tag")?;
                        let (ty, tl) = tk.int("an element type")?;
                        let (count, _) = tk.count("the number of elements in the block")?;
                        let k = nodes_of(ty).ok_or_else(|| unsupported(ty, tl))?;
                        let phys = usize::try_from(dim)
                            .ok()
                            .and_then(|d| entity_phys.get(d)?.get(entity).copied())
                            .unwrap_or(0);
                        for _ in 0..count {
                            let (tag, el) = tk.int("an element tag")?;
                            let mut ns = Vec::with_capacity(k);
                            for _ in 0..k {
                                ns.push(tk.int("an element node")?.0);
                            }
                            elems.push(Elem { tag, ty, nodes: ns, phys, line: el });
                        }
                    }
                } else {
                    let (count, _) = tk.count("the number of elements")?;
                    elems.reserve(cap(count, text));
                    for _ in 0..count {
                        let (tag, el) = tk.int("an element tag")?;
                        let (ty, tl) = tk.int("an element type")?;
                        let k = nodes_of(ty).ok_or_else(|| unsupported(ty, tl))?;
                        let (ntags, _) = tk.count("the number of element tags")?;
                        let mut phys = 0;
                        for j in 0..ntags {
                            let (v, _) = tk.int("an element tag value")?;
                            if j == 0 {
                                phys = v;
                            }
                        }
                        let mut ns = Vec::with_capacity(k);
                        for _ in 0..k {
                            ns.push(tk.int("an element node")?.0);
                        }
                        elems.push(Elem { tag, ty, nodes: ns, phys, line: el });
                    }
                }
                tk.end(name)?;
            }
            _ => tk.skip_section(name, line)?,
        }
    }
    if version.is_none() {
        return Err(bad(1, "not an MSH file: no $MeshFormat"));
    }
    line_names.sort();
    build(nodes, elems, &line_names, tk.line)
}

/// Turns the parsed sections into a mesh (see the module documentation).
fn build(
    mut nodes: Vec<(i64, f64, f64, usize)>,
    mut elems: Vec<Elem>,
    line_names: &LastByTag<String>,
    last_line: usize,
) -> Result<Mesh> {
    crate::sort::sort_by_u64_key(&mut nodes, |n| crate::sort::i64_key(n.0));
    if let Some(w) = nodes.windows(2).find(|w| w[0].0 == w[1].0) {
        return Err(bad(w[1].3, format!("node tag {} appears twice", w[1].0)));
    }
    crate::sort::sort_by_u64_key(&mut elems, |e| crate::sort::i64_key(e.tag));
    if let Some(w) = elems.windows(2).find(|w| w[0].tag == w[1].tag) {
        return Err(bad(w[1].line, format!("element tag {} appears twice", w[1].tag)));
    }
    let lookup = |tag: i64, line: usize| -> Result<usize> {
        nodes
            .binary_search_by_key(&tag, |n| n.0)
            .map_err(|_| bad(line, format!("node {tag} is not in $Nodes")))
    };
    let tri_type = elems.iter().find(|e| e.ty == 2 || e.ty == 9).map(|e| e.ty);
    let Some(tri_type) = tri_type else {
        return Err(bad(last_line, "the file has no triangles (element type 2 or 9)"));
    };
    if let Some(e) = elems.iter().find(|e| (e.ty == 2 || e.ty == 9) && e.ty != tri_type) {
        return Err(bad(e.line, "3-node and 6-node triangles are mixed"));
    }
    // Nodes used by triangles, renumbered in tag order.
    let mut new_id = vec![NONE; nodes.len()];
    for e in elems.iter().filter(|e| e.ty == tri_type) {
        for &t in &e.nodes {
            new_id[lookup(t, e.line)?] = 0;
        }
    }
    let mut coords = Vec::new();
    let mut next: u32 = 0;
    for (i, id) in new_id.iter_mut().enumerate() {
        if *id == 0 {
            if next == NONE - 1 {
                return Err(Error::TooLarge {
                    requested: nodes.len() as u64,
                    limit: NONE as u64 - 1,
                    what: "nodes",
                });
            }
            *id = next;
            next += 1;
            coords.extend_from_slice(&[nodes[i].1, nodes[i].2]);
        }
    }
    let mut elements = Vec::new();
    let mut lines = Vec::new();
    let mut marked_edges = Vec::new();
    for e in &elems {
        match e.ty {
            2 | 9 => {
                for &t in &e.nodes {
                    elements.push(new_id[lookup(t, e.line)?]);
                }
                lines.push(e.line);
            }
            1 | 8 => {
                // Lines whose nodes are not on triangles cannot be boundary sides: ignore them.
                let a = lookup(e.nodes[0], e.line)?;
                let b = lookup(e.nodes[1], e.line)?;
                if new_id[a] == NONE || new_id[b] == NONE {
                    continue;
                }
                let marker = if e.phys == 0 {
                    DEFAULT_MARKER
                } else {
                    match line_names.get(e.phys).and_then(|s| s.strip_prefix("marker ")) {
                        Some(m) => m.trim().parse::<i32>().map_err(|_| {
                            bad(
                                e.line,
                                format!("physical name \"marker {m}\" does not end in a 32-bit integer"),
                            )
                        })?,
                        None => i32::try_from(e.phys)
                            .map_err(|_| bad(e.line, format!("physical tag {} is too large", e.phys)))?,
                    }
                };
                marked_edges.push((new_id[a], new_id[b], marker));
            }
            _ => {}
        }
    }
    let order = if tri_type == 9 { 2 } else { 1 };
    assemble(Imported { coords, order, elements, lines, marked_edges })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn last_by_tag_keeps_the_last_value_of_each_tag() {
        let mut t = LastByTag::new();
        for (tag, v) in [(5, "a"), (-3, "b"), (5, "c"), (i64::MIN, "d"), (i64::MAX, "e"), (0, "f"), (-3, "g")]
        {
            t.push(tag, v);
        }
        t.sort();
        let got: Vec<Option<&str>> =
            [5, -3, i64::MIN, i64::MAX, 0, 1, -4].iter().map(|&k| t.get(k).copied()).collect();
        assert_eq!(got, [Some("c"), Some("g"), Some("d"), Some("e"), Some("f"), None, None]);
        assert_eq!(LastByTag::<i64>::new().get(0), None);
    }

    #[test]
    fn a_physical_name_given_twice_takes_the_last() {
        let file = |names: &str| {
            format!(
                "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n{names}$EndPhysicalNames\n\
                 $Nodes\n3\n1 0 0 0\n2 1 0 0\n3 0 1 0\n$EndNodes\n\
                 $Elements\n2\n1 1 2 7 7 1 2\n2 2 2 1 1 1 2 3\n$EndElements\n"
            )
        };
        let m = read_msh(&file("2\n1 7 \"marker 4\"\n1 7 \"marker 9\"\n")).unwrap();
        assert_eq!(m.boundary_markers[0], 9);
        // A name of another dimension with the same tag is not a line's.
        let m = read_msh(&file("2\n1 7 \"marker 4\"\n2 7 \"marker 9\"\n")).unwrap();
        assert_eq!(m.boundary_markers[0], 4);
    }
}
