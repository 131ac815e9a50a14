"""An nbgrader preprocessor the config of `exgen nbgrader` registers (it runs inside nbgrader,
never in a kernel; importing it needs nbgrader).

nbgrader 0.9's ``OverwriteCells.add_missing_cells`` puts a deleted test cell back right after
the source cell that came before it, and stops with a KeyError when that cell was deleted too
(a student who removed an answer cell together with its test cell): the whole notebook then
goes ungraded. ``RestoreMissingCells`` puts it after the nearest earlier source cell that is
still there (or first), so the test cell runs and grades what it finds.
"""

from __future__ import annotations

from nbgrader.preprocessors import OverwriteCells


class RestoreMissingCells(OverwriteCells):
    def add_missing_grade_cells(self, nb, resources):
        source_nb = self.gradebook.find_notebook(self.notebook_id, self.assignment_id)
        source_cells = {cell.name: cell for cell in source_nb.source_cells}
        order = [cell.name for cell in source_nb.source_cells]
        grade_cells = {cell.name: cell for cell in source_nb.grade_cells}
        solutions = {cell.name for cell in source_nb.solution_cells}
        for name in order:
            if name not in grade_cells:
                continue
            present = {cell.metadata["nbgrader"]["grade_id"]: i for i, cell in enumerate(nb.cells)
                       if "grade_id" in cell.metadata.get("nbgrader", {})}
            if name in present:
                continue
            self.log.warning("Missing grade cell %s encountered, adding to notebook", name)
            cell = self.missing_cell_transform(source_cells[name], grade_cells[name].max_score,
                                               is_solution=name in solutions)
            at = 0
            for previous in reversed(order[:order.index(name)]):
                if previous in present:
                    at = present[previous] + 1
                    break
            nb.cells.insert(at, cell)
        return nb, resources
