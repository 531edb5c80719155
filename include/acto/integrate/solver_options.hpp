#pragma once
// The three choices that shape the step's linear solve (IntegratorParameters): the Krylov
// solver, its preconditioner, and the paths of conjugate gradients. One header for the three
// enums: they are read, and validated, together. The method: docs/numerics.md.

namespace acto {

/// conjugate_gradient, the default: for a force Jacobian K that is symmetric negative
/// semi-definite (the Hessian of an energy, as every effect of acto has), the step's operator is
/// symmetric positive in the mobility's inner product, and CG takes one stiffness product per
/// iteration where BiCGStab takes two. A step whose Jacobian turns out otherwise (a breakdown or
/// a stall) is redone by BiCGStab, so the default serves any scene. bicgstab: Cytosim's solver,
/// for any Jacobian, and the only one that takes the isotropic, solids and schur preconditioners.
enum class Solver { bicgstab, conjugate_gradient };

/// none: the mobility alone (plain BiCGStab, or CG preconditioned by μP). block: the exact dense
/// block (I − θτ μP K_body)⁻¹ of every body; with CG, each body's exact block of its symmetric
/// system instead: the fibers' per axis and on their constraints, the solids' rigid
/// (integrate/body_block_preconditioner.hpp), the solids then not eliminated. The modes below
/// are BiCGStab's only (integrate/bicgstab_preconditioner.hpp). isotropic: for fibers, the
/// axis-averaged (I − θτ μ K_body)⁻¹ without the projection, an (n+1)² matrix applied to each
/// axis. solids: fibers left alone. Every mode but none gives each solid its exact block in its
/// rigid coordinates, J (I − θτ Ξ⁻¹ JᵀK J)⁻¹ (JᵀJ)⁻¹ Jᵀ (the Krylov vectors of a solid are rigid
/// motions J w). schur: isotropic, but the solids after the fibers (block Gauss–Seidel), so that
/// they see the fibers' correction through their links: the preconditioned operator is the
/// Schur complement on the fibers, at one more stiffness product.
enum class Preconditioner { none, block, isotropic, solids, schur };

/// The paths of conjugate gradients (preconditioner none). automatic: chosen by trials among
/// eliminating the solids (with or without the fibers' translations as coarse space), the
/// mobility alone and the body blocks (integrate/path_selection.hpp); always: the solids
/// eliminated (integrate/eliminated_solve.hpp); never: the mobility alone; coarse: the coarse
/// space always, on the eliminated path, or the body blocks' where the solids cannot be eliminated.
enum class Elimination { automatic, always, never, coarse };

}  // namespace acto
