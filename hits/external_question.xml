<?xml version="1.0" encoding="UTF-8"?>
<!-- The HIT as an MTurk ExternalQuestion. MTurk appends assignmentId, hitId,
     workerId and turkSubmitTo to the URL; ${BASE_URL} and ${PHASE} are filled
     by hits/print_hit.sh. -->
<ExternalQuestion xmlns="http://mechanicalturk.amazonaws.com/AWSMechanicalTurkDataSchemas/2006-07-14/ExternalQuestion.xsd">
  <ExternalURL>${BASE_URL}/?phase=${PHASE}</ExternalURL>
  <FrameHeight>800</FrameHeight>
</ExternalQuestion>
