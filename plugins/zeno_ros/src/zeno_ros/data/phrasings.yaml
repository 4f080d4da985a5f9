# yaml-language-server: $schema=../../../../../schemas/dataset-file.schema.json
# The writers' training phrasings, filtered (benchmarks/build_phrasings.py); none joins the dataset yet.
phrasings: {}
