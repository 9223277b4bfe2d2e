# Segmenter tests land here.
