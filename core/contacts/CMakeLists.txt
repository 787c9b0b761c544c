# kosei_core_contacts: ground contacts, their metrics, foot clean-up of the blend and its
# incremental form.
kosei_core_layer(contacts
  SOURCES
    blend_cleanup.cpp blend_contacts.cpp blend_output.cpp contact_metrics.cpp foot_cleanup.cpp
    ground_contact.cpp
  HEADERS
    blend_cleanup.h blend_contacts.h blend_output.h contact_metrics.h foot_cleanup.h
    ground_contact.h
  PUBLIC kosei_core_synthesis)
