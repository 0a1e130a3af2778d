//! The host's arrays and out-pointers made into slices and references, for both
//! FMI layers: NULL with a nonzero length, a misaligned pointer or an
//! impossible length is an error naming the argument (`what`), never a read.
//! A length of zero gives an empty slice without touching the pointer (the
//! standards allow NULL there).

use std::mem::size_of;

fn check<T>(p: *const T, n: usize, what: &str) -> Result<(), String> {
    if p.is_null() {
        return Err(format!("`{what}` is NULL but its length is {n}"));
    }
    if !p.is_aligned() {
        return Err(format!(
            "`{what}` = {p:p} is not aligned for its element type"
        ));
    }
    if n.checked_mul(size_of::<T>())
        .is_none_or(|b| b > isize::MAX as usize)
    {
        return Err(format!("`{what}`: length {n} is impossibly large"));
    }
    Ok(())
}

/// The host's input array of `n` elements.
///
/// # Safety
/// If `p` passes the checks it must point to `n` readable `T` that stay valid
/// and unchanged for `'a` (the FMI call's duration).
#[inline]
pub unsafe fn input<'a, T>(p: *const T, n: usize, what: &str) -> Result<&'a [T], String> {
    if n == 0 {
        return Ok(&[]);
    }
    check(p, n, what)?;
    Ok(unsafe { std::slice::from_raw_parts(p, n) })
}

/// The host's output array of `n` elements.
///
/// # Safety
/// If `p` passes the checks it must point to `n` writable `T`, not aliased,
/// valid for `'a` (the FMI call's duration).
#[inline]
pub unsafe fn output<'a, T>(p: *mut T, n: usize, what: &str) -> Result<&'a mut [T], String> {
    if n == 0 {
        return Ok(&mut []);
    }
    check(p, n, what)?;
    Ok(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// One output value.
///
/// # Safety
/// As [`output`] with `n = 1`.
pub unsafe fn out_ref<'a, T>(p: *mut T, what: &str) -> Result<&'a mut T, String> {
    if p.is_null() {
        return Err(format!("`{what}` is NULL"));
    }
    check(p, 1, what)?;
    Ok(unsafe { &mut *p })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn bad_pointers_are_errors_naming_the_argument() {
        let xs = [1.0f64, 2.0];
        assert_eq!(unsafe { input(xs.as_ptr(), 2, "x") }.unwrap(), &xs);
        assert!(unsafe { input::<f64>(std::ptr::null(), 0, "x") }
            .unwrap()
            .is_empty());
        let e = unsafe { input::<f64>(std::ptr::null(), 3, "vr") }.unwrap_err();
        assert_eq!(e, "`vr` is NULL but its length is 3");
        let odd = unsafe { xs.as_ptr().cast::<u8>().add(1) }.cast::<f64>();
        assert!(unsafe { input(odd, 1, "x") }
            .unwrap_err()
            .contains("not aligned"));
        let e = unsafe { input(xs.as_ptr(), usize::MAX / 4, "x") }.unwrap_err();
        assert!(e.contains("impossibly large"), "{e}");
        let e = unsafe { out_ref::<f64>(std::ptr::null_mut(), "flag") }.unwrap_err();
        assert_eq!(e, "`flag` is NULL");
    }
}
