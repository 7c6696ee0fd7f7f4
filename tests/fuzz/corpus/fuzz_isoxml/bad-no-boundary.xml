<?xml version="1.0" encoding="UTF-8"?>
<ISO11783_TaskData VersionMajor="4" VersionMinor="3" ManagementSoftwareManufacturer="AgroOffice"
                   ManagementSoftwareVersion="12.4.1" DataTransferOrigin="1">
  <CTR A="CTR1" B="Petrov Brothers"/>
  <PFD A="PFD1" C="Only a headland" D="10000" E="CTR1">
    <PLN A="10">
      <LSG A="1">
        <PNT A="2" C="42.150" D="24.750"/>
        <PNT A="2" C="42.150" D="24.751"/>
        <PNT A="2" C="42.151" D="24.751"/>
      </LSG>
    </PLN>
  </PFD>
</ISO11783_TaskData>
