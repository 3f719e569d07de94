# Importer and exporter plugins (issue 7). The interfaces will be declared in core/ and the
# built-in plugins linked statically from here; nothing is built in this folder yet.
