"""Files a researcher opens outside tonguepipe: VTU/PVD (ParaView) and XDMF through meshio, pictures, and
the browser viewer's files (``viewer*``). Export sits above the store and the analyses: it reads model,
study and store folders and writes new files; nothing below it imports it."""
