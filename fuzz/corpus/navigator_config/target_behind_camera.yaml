servo:
  law: sibvs-switching
