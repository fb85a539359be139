//! A zip archive of files stored as they are (the maps are PNGs, compressed already): what
//! the page downloads in place of a folder. PKWARE's APPNOTE 6.3, version 2.0 entries,
//! without zip64, so each file and the whole stay under 4 GiB.

/// `files` (name, bytes) as a zip archive; `None` past zip's 4 GiB without zip64.
pub fn store(files: &[(String, Vec<u8>)]) -> Option<Vec<u8>> {
    let mut out = Vec::new();
    let mut central = Vec::new();
    for (name, bytes) in files {
        let offset = u32::try_from(out.len()).ok()?;
        let size = u32::try_from(bytes.len()).ok()?;
        let crc = crc32fast::hash(bytes);
        let name = name.as_bytes();
        // version needed 2.0, no flags, stored, a fixed time (1980-01-01) for the same bytes.
        let common = |v: &mut Vec<u8>| {
            v.extend_from_slice(&20u16.to_le_bytes());
            v.extend_from_slice(&0u16.to_le_bytes());
            v.extend_from_slice(&0u16.to_le_bytes());
            v.extend_from_slice(&0u16.to_le_bytes());
            v.extend_from_slice(&0x21u16.to_le_bytes());
            v.extend_from_slice(&crc.to_le_bytes());
            v.extend_from_slice(&size.to_le_bytes());
            v.extend_from_slice(&size.to_le_bytes());
            v.extend_from_slice(&(name.len() as u16).to_le_bytes());
            v.extend_from_slice(&0u16.to_le_bytes());
        };
        out.extend_from_slice(&0x0403_4b50u32.to_le_bytes());
        common(&mut out);
        out.extend_from_slice(name);
        out.extend_from_slice(bytes);
        central.extend_from_slice(&0x0201_4b50u32.to_le_bytes());
        central.extend_from_slice(&20u16.to_le_bytes());
        common(&mut central);
        central.extend_from_slice(&[0; 10]);
        central.extend_from_slice(&offset.to_le_bytes());
        central.extend_from_slice(name);
    }
    let start = u32::try_from(out.len()).ok()?;
    let count = u16::try_from(files.len()).ok()?;
    let central_len = u32::try_from(central.len()).ok()?;
    out.extend_from_slice(&central);
    out.extend_from_slice(&0x0605_4b50u32.to_le_bytes());
    out.extend_from_slice(&[0; 4]);
    out.extend_from_slice(&count.to_le_bytes());
    out.extend_from_slice(&count.to_le_bytes());
    out.extend_from_slice(&central_len.to_le_bytes());
    out.extend_from_slice(&start.to_le_bytes());
    out.extend_from_slice(&0u16.to_le_bytes());
    u32::try_from(out.len()).ok()?;
    Some(out)
}

#[cfg(test)]
mod tests {
    /// The archive's directory finds each file, stored whole, with its CRC.
    #[test]
    fn the_directory_names_each_stored_file() {
        let files = vec![
            ("a.png".to_string(), b"first".to_vec()),
            ("maps.json".to_string(), b"{}\n".to_vec()),
        ];
        let z = super::store(&files).unwrap();
        let u16_at = |i: usize| u16::from_le_bytes([z[i], z[i + 1]]) as usize;
        let u32_at = |i: usize| u32::from_le_bytes(z[i..i + 4].try_into().unwrap()) as usize;
        let end = z.len() - 22;
        assert_eq!(u32_at(end), 0x0605_4b50);
        assert_eq!(u16_at(end + 10), 2);
        let mut at = u32_at(end + 16);
        for (name, bytes) in &files {
            assert_eq!(u32_at(at), 0x0201_4b50);
            assert_eq!(u32_at(at + 16), crc32fast::hash(bytes) as usize);
            let n = u16_at(at + 28);
            assert_eq!(&z[at + 46..at + 46 + n], name.as_bytes());
            let local = u32_at(at + 42);
            let data = local + 30 + u16_at(local + 26);
            assert_eq!(&z[data..data + bytes.len()], &bytes[..]);
            at += 46 + n;
        }
    }
}
