//! The operator-forwarding macros, nothing else.
//!
//! Each operator has one canonical implementation on references (`&a op &b`), written by hand
//! with its formula above it. These macros derive the other three forms (`a op b`, `a op &b`,
//! `&a op b`) and the assigning form (`a op= b`, `a op= &b`) from it.

/// Derives `T op T`, `T op &T`, `&T op T`, `T op= T` and `T op= &T` from `&T op &T`.
///
/// `forward_binop!([generics] Type, Rhs, Trait, method, AssignTrait, assign_method; where bounds)`
macro_rules! forward_binop {
    ([$($gen:tt)*] $ty:ty, $rhs:ty, $imp:ident, $method:ident, $imp_assign:ident, $method_assign:ident; $($bound:tt)*) => {
        impl<$($gen)*> core::ops::$imp<$rhs> for $ty where $($bound)* {
            type Output = $ty;
            #[inline]
            fn $method(self, rhs: $rhs) -> $ty {
                core::ops::$imp::$method(&self, &rhs)
            }
        }
        impl<'r, $($gen)*> core::ops::$imp<&'r $rhs> for $ty where $($bound)* {
            type Output = $ty;
            #[inline]
            fn $method(self, rhs: &'r $rhs) -> $ty {
                core::ops::$imp::$method(&self, rhs)
            }
        }
        impl<'l, $($gen)*> core::ops::$imp<$rhs> for &'l $ty where $($bound)* {
            type Output = $ty;
            #[inline]
            fn $method(self, rhs: $rhs) -> $ty {
                core::ops::$imp::$method(self, &rhs)
            }
        }
        impl<$($gen)*> core::ops::$imp_assign<$rhs> for $ty where $($bound)* {
            #[inline]
            fn $method_assign(&mut self, rhs: $rhs) {
                *self = core::ops::$imp::$method(&*self, &rhs);
            }
        }
        impl<'r, $($gen)*> core::ops::$imp_assign<&'r $rhs> for $ty where $($bound)* {
            #[inline]
            fn $method_assign(&mut self, rhs: &'r $rhs) {
                *self = core::ops::$imp::$method(&*self, rhs);
            }
        }
    };
}

/// Derives `-T` from `-&T`.
macro_rules! forward_neg {
    ([$($gen:tt)*] $ty:ty; $($bound:tt)*) => {
        impl<$($gen)*> core::ops::Neg for $ty where $($bound)* {
            type Output = $ty;
            #[inline]
            fn neg(self) -> $ty {
                core::ops::Neg::neg(&self)
            }
        }
    };
}
