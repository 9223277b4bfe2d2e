# Evaluation tests land here.
