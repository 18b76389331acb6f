# The lab store: schema and migrations, repositories, the recording writer and reader, CSV and
# session transfer. Engine specifics sit in their own subfolders.
imulab_module(store RECURSE DEPENDS platform model units text LIBS Qt6::Sql SQLite::SQLite3)
