# Built by `benchmarks/build_phrasings.py` from the writers' folders that `data.phrasings.sources` names
# (mmframework.dataset.phrasings): every phrasing equal or near (embedding similarity >= 0.95) to a test,
# development or exam command is left out. Do not edit: change the writers' files and rebuild.
phrasings: {}
