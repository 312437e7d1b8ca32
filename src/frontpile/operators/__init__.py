"""The strip's linear systems: the condensed operator and the banded one, and the store a run uses.

Three floors: :mod:`frontpile.fe` discretises the strip, this package condenses it onto the springs
(:mod:`.condensed`, by :mod:`.layers`) or keeps it banded (:mod:`.band`), both coupled to the springs
by :mod:`.coupling`; :mod:`frontpile.engine` evolves the state.  :mod:`.cost_model` chooses a run's store
(:func:`~.cost_model.choose`), :mod:`.cache` holds the operator cache and the store's batch sizes.

Nothing is imported here, so loading a saved operator does not load scipy.
"""
